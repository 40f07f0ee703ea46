// SPDX-License-Identifier: Apache-2.0
// The parameter values the importer's objects and its emitter fill in, one definition for all.
#pragma once

#include "scene/param_set.h"

#include <span>
#include <sstream>
#include <string>

namespace glint::pov {

inline ParamValue number(double v, const FileLoc& loc) {
    return ParamValue::ofNumber(v, loc);
}

inline ParamValue vec3(const Vec3d& v, const FileLoc& loc) {
    double a[3] = {v.x, v.y, v.z};
    return ParamValue::ofNumbers(std::span<const double>(a, 3), loc);
}

/// A transformation as text, every digit kept: materials placed alike share a key.
inline std::string transformKey(const Transform& t) {
    std::ostringstream ss;
    ss.precision(17);
    for (const auto& row : t.matrix().m)
        for (double v : row) ss << v << ',';
    return ss.str();
}

}  // namespace glint::pov
