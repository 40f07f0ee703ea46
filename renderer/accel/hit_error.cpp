// SPDX-License-Identifier: Apache-2.0
#include "accel/hit_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::accel {

PointWithError barycentricPoint(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, float b0,
                                float b1, float b2) {
    Vec3f p = p0 * b0 + p1 * b1 + p2 * b2;
    Vec3f pError = (abs(p0 * b0) + abs(p1 * b1) + abs(p2 * b2)) * gamma(7);
    return {p, pError};
}

PointWithError rayPoint(const Vec3f& o, const Vec3f& d, float t, int roundings) {
    Vec3d exact = Vec3d(o) + Vec3d(d) * double(t);
    Vec3f p(exact);
    // Embree's t: v0 - o (1 rounding), the edges and their cross product (3), the two dot
    // products of three terms (3 each, on numerator and denominator) and its reciprocal refined
    // by one Newton step (2): 9 relative errors on the distance from o, whose terms are at most
    // |o| and |t d| in size; and 1 for rounding the point once.
    Vec3f along = abs(o) + abs(d * t);
    Vec3f pError = along * gamma(9 + roundings) + abs(p) * gamma(1);
    return {p, {nextFloatUp(pError.x), nextFloatUp(pError.y), nextFloatUp(pError.z)}};
}

Vec3f addEmbreePlaneError(const Vec3f& pError, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2) {
    Vec3d v0(p0), v1(p1), v2(p2);
    Vec3d a = abs(v0 - v1), b = abs(v2 - v0), c = abs(v2 - v1);
    Vec3d normal = cross(v0 - v1, v2 - v0);
    double normalLength = length(normal);
    if (!(normalLength > 0)) return pError;
    Vec3d n = normal / normalLength;
    // Each edge is one rounded subtraction and each normal component a difference of two rounded
    // products, so component i is off by at most gamma(4) times its products' magnitudes; only
    // the part of that error across the normal tilts the plane. (putWidestAngleFirst keeps this
    // small except for needles, whose every pair of edges cancels.)
    Vec3d products{a.y * b.z + a.z * b.y, a.z * b.x + a.x * b.z, a.x * b.y + a.y * b.x};
    double across = 0;
    for (int i = 0; i < 3; ++i) across += products[i] * std::sqrt(std::max(0.0, 1 - n[i] * n[i]));
    double extent = std::max({length(a), length(b), length(c)});
    float tilt = nextFloatUp(float(double(gamma(4)) * across / normalLength * extent));
    return {nextFloatUp(pError.x + tilt), nextFloatUp(pError.y + tilt),
            nextFloatUp(pError.z + tilt)};
}

void putWidestAngleFirst(const Vec3f* positions, uint32_t* indices, size_t triangles) {
    for (size_t t = 0; t < triangles; ++t) {
        uint32_t* tri = indices + 3 * t;
        int widest = 0;
        double lowestCosine = 2;
        for (int k = 0; k < 3; ++k) {
            Vec3d a(positions[tri[k]]), b(positions[tri[(k + 1) % 3]]),
                c(positions[tri[(k + 2) % 3]]);
            Vec3d u = b - a, v = c - a;
            double uu = dot(u, u), vv = dot(v, v);
            if (!(uu > 0 && vv > 0)) break;  // degenerate: leave it as it is
            double cosine = dot(u, v) / std::sqrt(uu * vv);
            if (cosine < lowestCosine) lowestCosine = cosine, widest = k;
        }
        std::rotate(tri, tri + widest, tri + 3);
    }
}

Vec3f addCurvatureSag(const Vec3f& pError, float radius) {
    if (!(radius < std::numeric_limits<float>::infinity())) return pError;
    double e2 = dot(Vec3d(pError), Vec3d(pError));
    double sag =
        radius > 0 ? std::min(e2 / (2 * double(radius)), 2 * std::sqrt(e2)) : 2 * std::sqrt(e2);
    float g = nextFloatUp(float(sag));
    return {nextFloatUp(pError.x + g), nextFloatUp(pError.y + g), nextFloatUp(pError.z + g)};
}

}  // namespace glint::accel
