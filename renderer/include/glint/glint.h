// SPDX-License-Identifier: Apache-2.0
// The Glint plugin SDK: include this one header.
#pragma once

#include <glint/area_grid.h>

#include <glint/camera.h>
#include <glint/counters.h>
#include <glint/error.h>
#include <glint/files.h>
#include <glint/fresnel.h>
#include <glint/integrator.h>
#include <glint/light.h>
#include <glint/material.h>
#include <glint/math.h>
#include <glint/memory.h>
#include <glint/microfacet.h>
#include <glint/object.h>
#include <glint/output.h>
#include <glint/params.h>
#include <glint/placement.h>
#include <glint/plugin.h>
#include <glint/rng.h>
#include <glint/roots.h>
#include <glint/scene.h>
#include <glint/shading.h>
#include <glint/shape.h>
#include <glint/texture.h>
#include <glint/version.h>
