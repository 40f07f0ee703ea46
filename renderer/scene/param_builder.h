// SPDX-License-Identifier: Apache-2.0
// Checks a front end's ParamSet against a plugin's schema and builds the typed ParamDict the
// plugin's factory reads. Every front end goes through here, so every one gets the same checks
// and the same file:line:col messages.
#pragma once

#include "scene/param_set.h"

#include <glint/params.h>
#include <glint/shape.h>

#include <functional>
#include <span>
#include <string>
#include <string_view>

namespace glint {

/// Resolves the name in a Reference parameter to an object; throws glint::Error at `loc` when
/// there is no such object.
using ReferenceResolver = std::function<Object*(const std::string& name, const FileLoc& loc)>;

/// Creates a nested shape (a CSG operand) from its description.
using ShapeFactory = std::function<ChildShape(const ObjectDesc& object)>;

/// Creates a nested texture from its description; the scene owns it.
using TextureFactory = std::function<const Texture*(const ObjectDesc& object)>;

struct ParamBuildOptions {
    ReferenceResolver resolveReference;
    ShapeFactory createShape;
    TextureFactory createTexture;
    /// What the object's world-space positions map to (ParamDict::renderFromWorld).
    Transform renderFromWorld;
    /// Subtracted from every Point parameter, given or default (see ParamType::Point).
    Vec3d pivot;
};

/// Checks every parameter of `params` against `schema` (unknown name, wrong type, missing
/// required value are errors at their file:line:col) and returns the typed parameters, with
/// defaults filled in for those not given. Relative Path values resolve against the folder of
/// the file they were written in. `typeName` is used in messages; `objectLoc` is where the
/// object was written.
ParamDict buildParams(const ParamSet& params, const FileLoc& objectLoc, std::string_view typeName,
                      std::span<const ParamSpec> schema, const ParamBuildOptions& options);

/// Glint's transform syntax, shared by every front end that has no transforms of its own: one
/// operation object or a list of them, applied in the order written (the first operation is
/// applied to the object first, as in POV-Ray):
///   {"translate": [x, y, z]}, {"scale": s | [x, y, z]}, {"rotate": [degrees, ax, ay, az]},
///   {"rotate_x"|"rotate_y"|"rotate_z": degrees}, {"matrix": [16 numbers, row-major]}.
/// A Transform value (a front end's own) is taken as it is.
Transform transformFromValue(const ParamValue& value);

/// Throws if the parameters given were not all read by the factory.
void reportUnread(const ParamDict& params, std::string_view typeName);

}  // namespace glint
