// SPDX-License-Identifier: Apache-2.0
/**
 * intersection — the volume common to all children (POV-Ray intersection)
 *
 * | parameter | type    | default  | meaning                                                    |
 * |-----------|---------|----------|------------------------------------------------------------|
 * | children  | shape[] | required | the operands, 2 or more: nested shape objects with "type", |
 * |           |         |          | an optional "transform" and their own parameters           |
 * | method    | string  | "robust" | "robust" (coincident crossings grouped by their error      |
 * |           |         |          | bounds) or "naive" (textbook classification)                |
 *
 * Every child must be a solid (or a half-space). Only the parts of each child's surface that
 * lie inside all the others remain. Bounded when any child is: the intersection of a sphere
 * and a half-space is, and its bounds are the intersection of the bounded children's.
 *
 * The whole tree is one primitive: Embree bounds it once and the plugin classifies the ray
 * against the children (common/csg.h explains how). Children take no "material",
 * "name" or "instances": the CSG object's own apply to all of its surfaces. CSG objects nest.
 */
#include "common/csg.h"

namespace {

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    return glint::shapes::Csg::create(glint::shapes::Operation::Intersection, params);
}

}  // namespace

// Registered by the csg module (modules/csg.cpp).
GLINT_TYPE(kIntersectionType, glint::Kind::Shape, "intersection",
           "CSG intersection: the volume common to all children", glint::shapes::kCsgParams, create)
