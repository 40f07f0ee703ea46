// SPDX-License-Identifier: Apache-2.0
// The csg plugin module (glint_csg.so): the four CSG types share the Csg shape
// (common/csg.h), so they are built and loaded as one module; each type keeps its own source,
// named after it, with its doc block.
#include <glint/plugin.h>

extern const glint::TypeDescriptor kUnionType, kIntersectionType, kDifferenceType, kMergeType;

GLINT_PLUGIN_MODULE("csg", kUnionType, kIntersectionType, kDifferenceType, kMergeType)
