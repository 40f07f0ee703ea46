// SPDX-License-Identifier: Apache-2.0
// The parameter values the importer's objects and its emitter fill in, one definition for all.
#pragma once

#include "scene/param_set.h"

#include <span>

namespace glint::pov {

inline ParamValue number(double v, const FileLoc& loc) {
    return ParamValue::ofNumber(v, loc);
}

inline ParamValue vec3(const Vec3d& v, const FileLoc& loc) {
    double a[3] = {v.x, v.y, v.z};
    return ParamValue::ofNumbers(std::span<const double>(a, 3), loc);
}

}  // namespace glint::pov
