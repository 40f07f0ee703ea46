// SPDX-License-Identifier: Apache-2.0
/**
 * union — every surface of every child (POV-Ray union)
 *
 * | parameter | type    | default  | meaning                                                    |
 * |-----------|---------|----------|------------------------------------------------------------|
 * | children  | shape[] | required | the operands, 2 or more: nested shape objects with "type", |
 * |           |         |          | an optional "transform" and their own parameters           |
 * | method    | string  | "robust" | "robust" (coincident crossings grouped by their error      |
 * |           |         |          | bounds) or "naive" (textbook classification)                |
 *
 * A grouping: the closest hit of any child, interior surfaces included (use merge to drop
 * them). The children need not be solids; the union is a solid when all of them are, with
 * inside() true in any child. Bounded when every child is. Nothing is classified, so both
 * methods give the same hits.
 *
 * The whole tree is one primitive: Embree bounds it once and the plugin classifies the ray
 * against the children (common/csg.h explains how). Children take no "material",
 * "name" or "instances": the CSG object's own apply to all of its surfaces. CSG objects nest.
 */
#include "common/csg.h"

namespace {

glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
    return glint::shapes::Csg::create(glint::shapes::Operation::Union, params);
}

}  // namespace

// Registered by the csg module (modules/csg.cpp).
GLINT_TYPE(kUnionType, glint::Kind::Shape, "union", "CSG union: all surfaces of all children",
           glint::shapes::kCsgParams, create)
