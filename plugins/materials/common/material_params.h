// SPDX-License-Identifier: Apache-2.0
// Parameter reads with the checks the physically based materials share, reported at the
// parameter's position.
#pragma once

#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace glint::materials {

/// A float parameter in [lo, hi].
inline float floatIn(const ParamDict& params, const char* name, float lo, float hi) {
    float v = params.getFloat(name);
    if (!(v >= lo && v <= hi)) {
        std::ostringstream message;
        message << "must be from " << lo << " to " << hi;
        params.error(name, message.str());
    }
    return v;
}

/// `c` with every channel clamped to [0, 1]: a factor times a texture read as a reflectance.
inline Colour clampUnit(const Colour& c) {
    return {std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f), std::clamp(c.b, 0.f, 1.f)};
}

/// A colour parameter with every channel in [0, 1]: a reflectance, which more would make a
/// surface reflect more light than it receives.
inline Colour unitColour(const ParamDict& params, const char* name) {
    Colour c = params.getColour(name);
    for (float v : {c.r, c.g, c.b})
        if (!(v >= 0 && v <= 1)) params.error(name, "every channel must be from 0 to 1");
    return c;
}

/// A colour parameter with every channel finite and >= 0 (> 0 with `positive`).
inline Colour nonNegativeColour(const ParamDict& params, const char* name, bool positive = false) {
    Colour c = params.getColour(name);
    for (float v : {c.r, c.g, c.b})
        if (!std::isfinite(v) || v < 0 || (positive && v == 0))
            params.error(name, positive ? "every channel must be positive and finite"
                                        : "every channel must be non-negative and finite");
    return c;
}

}  // namespace glint::materials
