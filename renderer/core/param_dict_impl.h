// SPDX-License-Identifier: Apache-2.0
// The inside of ParamDict: typed entries the host fills (scene/param_builder.cpp) and plugins
// read through the SDK getters (core/param_dict.cpp). Numbers are kept in double as the scene
// wrote them and rounded to float only when a plugin asks for float.
#pragma once

#include <glint/params.h>
#include <glint/shape.h>

#include <string>
#include <variant>
#include <vector>

namespace glint {

struct ParamEntry {
    std::string name;
    ParamType type;
    FileLoc loc;
    bool given = false;
    mutable bool read = false;
    std::variant<std::monostate, bool, int, double, Vec3d, Colour, std::string, Transform,
                 std::vector<double>, std::vector<int>, std::vector<Vec3d>,
                 std::vector<std::string>, Object*, std::vector<ChildShape>, const Texture*,
                 std::vector<Object*>>
        value{};
};

struct ParamDict::Impl {
    std::string typeName;
    FileLoc objectLoc;
    Transform renderFromWorld;
    std::vector<ParamEntry> entries;

    /// The entry `name`, marked read; throws when the plugin asks for an undeclared name or
    /// another type than it declared (a plugin bug, reported at the object).
    const ParamEntry& lookup(std::string_view name, ParamType type) const;
    const ParamEntry* find(std::string_view name) const;
};

}  // namespace glint
