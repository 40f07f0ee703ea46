// SPDX-License-Identifier: Apache-2.0
// JSON values as format-neutral parameter values: what the JSON front end hands the builder.
#pragma once

#include "scene/json.h"
#include "scene/param_set.h"

#include <span>
#include <string_view>

namespace glint {

/// The value tree of `v`; a JSON object becomes a nested ObjectDesc whose "type" member, if any,
/// names its type.
ParamValue fromJson(const json::Value& v);

/// The object `v` as a scene object description: its "type" (required when `needsType`) and
/// every other member, except those in `skipKeys` (the caller's: "name", "material", ...), as
/// parameters. `kind` names the object in messages ("shape").
ObjectDesc objectFromJson(const json::Value& v, std::string_view kind,
                          std::span<const std::string_view> skipKeys, bool needsType = true);

}  // namespace glint
