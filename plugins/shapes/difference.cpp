// SPDX-License-Identifier: Apache-2.0
/**
 * difference — the first child minus all the others (POV-Ray difference)
 *
 * | parameter | type    | default  | meaning                                                    |
 * |-----------|---------|----------|------------------------------------------------------------|
 * | children  | shape[] | required | the operands, 2 or more: nested shape objects with "type", |
 * |           |         |          | an optional "transform" and their own parameters           |
 * | method    | string  | "robust" | "robust" (coincident crossings grouped by their error      |
 * |           |         |          | bounds) or "naive" (textbook classification)                |
 *
 * Every child must be a solid (or a half-space). The first child's surface outside the
 * others remains, and the others' surfaces inside the first, with their normals turned round
 * so that they point out of the result (into the cavity they cut). Bounds are the first
 * child's, bounded when it is.
 *
 * The whole tree is one primitive: Embree bounds it once and the plugin classifies the ray
 * against the children (common/csg.h explains how). Children take no "material",
 * "name" or "instances": the CSG object's own apply to all of its surfaces. CSG objects nest.
 */
#include "common/csg.h"

namespace {

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    return glint::shapes::Csg::create(glint::shapes::Operation::Difference, params);
}

}  // namespace

// Registered by the csg module (modules/csg.cpp).
GLINT_TYPE(kDifferenceType, glint::Kind::Shape, "difference",
           "CSG difference: the first child minus the others", glint::shapes::kCsgParams, create)
