// SPDX-License-Identifier: Apache-2.0
// The quadrics plugin module (glint_quadrics.so): the general quadric and its three named
// parameterisations share one intersector (common/quadric_surface.h), so they are built and
// loaded as one module; each type keeps its own source, named after it, with its doc block.
#include <glint/plugin.h>

extern const glint::TypeDescriptor kQuadricType, kEllipsoidType, kParaboloidType, kHyperboloidType;

GLINT_PLUGIN_MODULE("quadrics", kQuadricType, kEllipsoidType, kParaboloidType, kHyperboloidType)
