// SPDX-License-Identifier: Apache-2.0
// Closed forms of the light emitters deliver, for the path tracer's tests.
#pragma once

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace glint::test {

// Irradiance at `p` (surface normal n) from a Lambertian polygon of radiance L entirely above
// p's horizon: Lambert's formula, E = L / 2 sum_i beta_i n . (r_i x r_i+1) / |r_i x r_i+1|, with
// r_i the unit directions to the vertices and beta_i the angle between neighbours. Its sign
// follows the winding; the magnitude is the irradiance.
inline double polygonIrradiance(const std::vector<Vec3d>& vertices, const Vec3d& p, const Vec3d& n,
                                double L) {
    double sum = 0;
    for (size_t i = 0; i < vertices.size(); ++i) {
        Vec3d a = normalize(vertices[i] - p);
        Vec3d b = normalize(vertices[(i + 1) % vertices.size()] - p);
        Vec3d c = cross(a, b);
        sum += std::acos(std::clamp(dot(a, b), -1.0, 1.0)) * dot(n, c) / length(c);
    }
    return std::abs(sum) * L / 2;
}

}  // namespace glint::test
