// SPDX-License-Identifier: Apache-2.0
// What the cylinder and the cone share: shapes about an axis from `base` to `cap`, intersected
// in a local frame where that axis is +y, and their crossings as (t, part, entering).
#pragma once

#include <glint/glint.h>

#include <cmath>
#include <limits>
#include <utility>

namespace glint_axial {

using glint::Vec3d;
using glint::Vec3f;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPiD = 3.14159265358979323846;
/// Which part of the shape a crossing is on.
constexpr int kSide = -1, kBottom = 0, kTop = 1;

inline Vec3f finiteVec3(const glint::ParamDict& params, const char* name) {
    Vec3f v = params.getVec3(name);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        params.error(name, "must be finite");
    return v;
}

/// Orthonormal frame (u, w, v), right-handed (u x w = v), around the unit axis w. An axis along
/// a world axis gets world axes exactly: the reference is the world axis least aligned with w.
struct Frame {
    Vec3d u, v, w;
    explicit Frame(const Vec3d& axis) : w(axis) {
        Vec3d aw = glint::abs(w);
        Vec3d ref = aw.x <= aw.y && aw.x <= aw.z ? Vec3d{1, 0, 0}
                    : aw.y <= aw.z               ? Vec3d{0, 1, 0}
                                                 : Vec3d{0, 0, 1};
        u = glint::normalize(ref - w * glint::dot(w, ref));
        v = glint::cross(u, w);
    }
    Vec3d toLocal(const Vec3d& a) const {
        return {glint::dot(a, u), glint::dot(a, w), glint::dot(a, v)};
    }
    Vec3d toWorld(const Vec3d& a) const { return u * a.x + w * a.y + v * a.z; }
};

struct Crossing {
    double t;  // ray parameter (the shape may shift it to a nearer origin)
    int part;
    bool entering;
};

/// The ray's interval within the slab 0 <= y <= height of the local frame, and which cap it
/// enters (f0) and leaves (f1) through. False when a ray parallel to the caps runs outside.
inline bool slabInterval(const Vec3d& o, const Vec3d& d, double height, double* s0, double* s1,
                         int* f0, int* f1) {
    *s0 = -kInf, *s1 = kInf;
    *f0 = kBottom, *f1 = kTop;
    if (d.y == 0) return !(o.y < 0 || o.y > height);
    *s0 = -o.y / d.y;
    *s1 = (height - o.y) / d.y;
    if (*s0 > *s1) {
        std::swap(*s0, *s1);
        std::swap(*f0, *f1);
    }
    return true;
}

}  // namespace glint_axial
