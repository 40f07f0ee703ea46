// SPDX-License-Identifier: Apache-2.0
// Parameter reads with the checks several shapes share, reported at the parameter's position.
#pragma once

#include <glint/glint.h>

#include <cmath>

namespace glint::shapes {

/// Reads a vec3 parameter that must be finite in every component.
inline glint::Vec3f finiteVec3(const glint::ParamDict& params, const char* name) {
    glint::Vec3f v = params.getVec3(name);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        params.error(name, "must be finite");
    return v;
}

/// Reads a float parameter that must be finite and positive.
inline float positiveFloat(const glint::ParamDict& params, const char* name) {
    float v = params.getFloat(name);
    if (!(v > 0) || !std::isfinite(v)) params.error(name, "must be positive and finite");
    return v;
}

}  // namespace glint::shapes
