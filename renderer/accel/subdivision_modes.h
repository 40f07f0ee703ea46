// SPDX-License-Identifier: Apache-2.0
// OpenSubdiv's options for a cage (its boundary, sharpness and face-varying interpolation) as
// Embree's subdivision modes and crease weights, so that both renderers subdivide one cage alike.
#pragma once

#include <glint/shape.h>

#include <embree3/rtcore.h>

#include <optional>

namespace glint::accel {

/// OpenSubdiv's vertex boundary interpolation as Embree's mode for the cage's own topology.
RTCSubdivisionMode embreeBoundary(SubdivisionCage::Boundary b);

/// A crease or corner sharpness in Embree's terms: OpenSubdiv's 10 and more is infinity.
float embreeSharpness(float s);

/// The mode for the face-varying uv topology; none where Embree has no match.
std::optional<RTCSubdivisionMode> embreeUvMode(SubdivisionCage::UvInterpolation mode);

}  // namespace glint::accel
