// SPDX-License-Identifier: Apache-2.0
// What the cylinder and the cone share: shapes about an axis from `base` to `cap`, intersected
// in a local frame where that axis is +y, and their crossings (quadratic_crossings.h) with the
// parts below.
#pragma once

#include <glint/glint.h>

#include "checked_params.h"
#include "quadratic_crossings.h"

#include <cmath>
#include <utility>

namespace glint::shapes {

/// Which part of an axial shape a crossing is on.
inline constexpr int kSide = -1, kBottom = 0, kTop = 1;

/// Orthonormal frame (u, w, v), right-handed (u x w = v), around the unit axis w. An axis along
/// a world axis gets world axes exactly: the reference is the world axis least aligned with w.
struct AxialFrame {
    Vec3d u, v, w;
    explicit AxialFrame(const Vec3d& axis) : w(axis) {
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

}  // namespace glint::shapes
