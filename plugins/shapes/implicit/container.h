// SPDX-License-Identifier: Apache-2.0
// An implicit surface's `contained_by` region, a box or a sphere: where along a ray the
// function is searched, which points are inside, and the caps where the solid meets it.
#pragma once

#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::implicit {

struct Container {
    enum class Kind { Box, Sphere } kind = Kind::Box;
    Vec3d lo{-1, -1, -1}, hi{1, 1, 1};  // Box
    Vec3d center;                       // Sphere
    double radius = 1;

    /// Strictly inside (points on the boundary are outside, as Shape::inside() wants).
    bool contains(const Vec3d& p) const {
        if (kind == Kind::Box)
            return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z;
        Vec3d q = p - center;
        return dot(q, q) < radius * radius;
    }

    /// The ray's parameter interval inside the container, in double; false when it misses.
    /// The box's slab ends are exact quotients rounded once; the sphere's roots come from the
    /// stable quadratic about the ray's closest point.
    bool clip(const Vec3d& o, const Vec3d& d, double* t0, double* t1) const {
        if (kind == Kind::Box) {
            double a = -std::numeric_limits<double>::infinity(), b = -a;
            for (int i = 0; i < 3; ++i) {
                if (d[i] == 0) {
                    if (o[i] < lo[i] || o[i] > hi[i]) return false;
                    continue;
                }
                double u = (lo[i] - o[i]) / d[i], v = (hi[i] - o[i]) / d[i];
                if (u > v) std::swap(u, v);
                a = std::max(a, u);
                b = std::min(b, v);
            }
            *t0 = a;
            *t1 = b;
            return a < b;
        }
        Vec3d q = o - center;
        double dd = dot(d, d);
        double tc = -dot(q, d) / dd;
        Vec3d c = q + d * tc;
        double h = radius * radius - dot(c, c);
        if (!(h > 0)) return false;
        double s = std::sqrt(h / dd);
        *t0 = tc - s;
        *t1 = tc + s;
        return true;
    }

    /// Outward unit normal of the container at its boundary point p.
    Vec3d normal(const Vec3d& p) const {
        if (kind == Kind::Sphere) return normalize(p - center);
        // The face p lies on: the axis where p is closest to a face, relative to the box size.
        int axis = 0;
        double best = std::numeric_limits<double>::infinity(), sign = 1;
        for (int i = 0; i < 3; ++i) {
            double ext = hi[i] - lo[i];
            double dl = std::abs(p[i] - lo[i]) / ext, dh = std::abs(p[i] - hi[i]) / ext;
            if (dl < best) {
                best = dl;
                axis = i;
                sign = -1;
            }
            if (dh < best) {
                best = dh;
                axis = i;
                sign = 1;
            }
        }
        Vec3d n;
        n[axis] = sign;
        return n;
    }
    /// The point of the boundary that p (computed near it) stands for: the face coordinate set
    /// exactly, or p projected radially onto the sphere.
    Vec3d snap(const Vec3d& p) const {
        if (kind == Kind::Sphere) return center + normalize(p - center) * radius;
        Vec3d n = normal(p), q = p;
        for (int i = 0; i < 3; ++i)
            if (n[i] != 0) q[i] = n[i] > 0 ? hi[i] : lo[i];
        for (int i = 0; i < 3; ++i) q[i] = std::clamp(q[i], lo[i], hi[i]);
        return q;
    }
    /// Size of the container (its largest extent), and the largest coordinate magnitude in it.
    double extent() const {
        if (kind == Kind::Sphere) return 2 * radius;
        return maxComponent(hi - lo);
    }
    double magnitude() const {
        if (kind == Kind::Sphere) return maxComponent(abs(center)) + radius;
        return std::max(maxComponent(abs(lo)), maxComponent(abs(hi)));
    }
    Bounds3f bounds() const {
        // Widened by the hit points' error bounds (a few ulps of the largest coordinate) and
        // rounded outward to float.
        double pad = gammaD(8) * magnitude() + double(gamma(2)) * magnitude();
        Vec3d a = kind == Kind::Box ? lo : center - Vec3d{radius, radius, radius};
        Vec3d b = kind == Kind::Box ? hi : center + Vec3d{radius, radius, radius};
        Bounds3f r;
        r.extend(Vec3f{nextFloatDown(float(a.x - pad)), nextFloatDown(float(a.y - pad)),
                       nextFloatDown(float(a.z - pad))});
        r.extend(Vec3f{nextFloatUp(float(b.x + pad)), nextFloatUp(float(b.y + pad)),
                       nextFloatUp(float(b.z + pad))});
        return r;
    }
};

}  // namespace glint::implicit
