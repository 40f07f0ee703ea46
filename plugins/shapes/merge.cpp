// SPDX-License-Identifier: Apache-2.0
/**
 * merge — the union of the children without interior surfaces (POV-Ray merge)
 *
 * | parameter | type    | default  | meaning                                                    |
 * |-----------|---------|----------|------------------------------------------------------------|
 * | children  | shape[] | required | the operands, 2 or more: nested shape objects with "type", |
 * |           |         |          | an optional "transform" and their own parameters           |
 * | method    | string  | "robust" | "robust" (coincident crossings grouped by their error      |
 * |           |         |          | bounds) or "naive" (textbook classification)                |
 *
 * Every child must be a solid (or a half-space). Only the boundary of the union of the
 * volumes remains -- what a transparent union needs, where interior surfaces would show.
 * Bounded when every child is.
 *
 * The whole tree is one primitive: Embree bounds it once and the plugin classifies the ray
 * against the children (common/csg.h explains how). Children take no "material",
 * "name" or "instances": the CSG object's own apply to all of its surfaces. CSG objects nest.
 */
#include "common/csg.h"

namespace {

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    return glint::shapes::Csg::create(glint::shapes::Operation::Merge, params);
}

}  // namespace

// Registered by the csg module (modules/csg.cpp).
GLINT_TYPE(kMergeType, glint::Kind::Shape, "merge",
           "CSG merge: union of solids without interior surfaces", glint::shapes::kCsgParams,
           create)
