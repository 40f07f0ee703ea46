// SPDX-License-Identifier: Apache-2.0
// Builds a ParamDict from a JSON object, checking it against a type's schema.
#pragma once

#include "scene/json.h"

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

/// Creates a nested shape (a CSG operand) from its JSON object.
using ShapeFactory = std::function<ChildShape(const json::Value& object)>;

struct ParamBuildOptions {
    /// Keys of `object` handled by the caller (e.g. "type", "name", "transform").
    std::span<const std::string_view> reservedKeys;
    ReferenceResolver resolveReference;
    /// Directory that relative Path parameters are resolved against.
    std::string baseDirectory;
    ShapeFactory createShape;
};

/// Checks every member of `object` against `schema` (unknown key, wrong type, missing required
/// value are errors at their file:line:col) and returns the typed parameters, with defaults
/// filled in for those not given. `typeName` is used in messages.
ParamDict buildParams(const json::Value& object, std::string_view typeName,
                      std::span<const ParamSpec> schema, const ParamBuildOptions& options);

/// Parses a transform: one operation object or an array of them, applied in the order written
/// (the first operation is applied to the object first, as in POV-Ray):
///   {"translate": [x, y, z]}, {"scale": s | [x, y, z]}, {"rotate": [degrees, ax, ay, az]},
///   {"rotate_x"|"rotate_y"|"rotate_z": degrees}, {"matrix": [16 numbers, row-major]}.
Transform parseTransform(const json::Value& value);

/// Throws if the parameters given were not all read by the factory.
void reportUnread(const ParamDict& params, std::string_view typeName);

}  // namespace glint
