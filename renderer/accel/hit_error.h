// SPDX-License-Identifier: Apache-2.0
// The error bounds of hit points and where spawned rays start, as pure functions of points,
// bounds and (for settling) a point classifier: they hold the layer's numerics, which decide
// whether a spawned ray can hit the surface it leaves, and they are kept free of Embree types
// so that unit tests can check each bound against exact values without building a scene.
#pragma once

#include <glint/math.h>

#include <cstddef>
#include <cstdint>

namespace glint::accel {

/// A point and a conservative per-axis bound on its absolute error.
struct PointWithError {
    Vec3f p;
    Vec3f pError;
};

/// The point b0 p0 + b1 p1 + b2 p2 of a triangle rebuilt from its barycentrics, rather than
/// from o + t d, whose error grows with t; the bound is pbrt-v4's gamma(7) sum |b_i p_i|
/// (section 6.8.5). b0 is 1 - b1 - b2 as the caller rounded it.
PointWithError barycentricPoint(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, float b0,
                                float b1, float b2);

/// The point o + t d of a hit on triangles Embree made itself (the grid it tessellates a
/// subdivision patch into), which Glint cannot rebuild from barycentrics. The bound covers the
/// point's rounding and the error of Embree's float t: its triangle test rounds the vertex
/// offset from o, the normal and two dot products, and approximates the division, each a
/// relative error on the point's distance along the ray and from o. `roundings` adds the
/// roundings of the ray itself (an instance's object-space ray is mapped by Embree in float).
PointWithError rayPoint(const Vec3f& o, const Vec3f& d, float t, int roundings = 0);

/// Embree intersects a triangle with the plane of its float normal e2 x e1 (Moeller-Trumbore),
/// whose cross product cancels for long thin triangles: the plane it tests may be tilted against
/// the true one by the normal's error across it, and so lie off the triangle by that tilt times
/// the triangle's extent. A spawned ray offset by less would hit the triangle it leaves (shadow
/// acne on a finely segmented cylinder's 1900:1 sides). Returns `pError` grown by that distance.
Vec3f addEmbreePlaneError(const Vec3f& pError, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2);

/// Embree's triangle test uses the normal (v2 - v0) x (v0 - v1) of the edges at v0. At a
/// sliver's narrow corner those edges are nearly parallel and the product cancels (a quad of a
/// finely segmented cylinder split into two 1900:1 triangles: one of them would get a plane
/// tilted by 1e-4, and it sticks out above its neighbour). Rotates each triangle's corners,
/// which keeps its winding, so that v0 is its widest angle: the product is then well
/// conditioned for every triangle with an angle near 90 degrees, which is what split quads
/// have. Degenerate triangles are left as they are.
void putWidestAngleFirst(const Vec3f* positions, uint32_t* indices, size_t triangles);

/// Grows an error box by the sag of a surface of curvature radius `radius` across it (see
/// ShapeHit::curvatureRadius): |pError|^2 / (2 radius), never more than the box's diagonal
/// (every surface point in the box is that close to the tangent plane). Infinite radius: flat.
Vec3f addCurvatureSag(const Vec3f& pError, float radius);

/// SurfaceHit::settleOrigin's search for solids. The origin offset along ng is right on a
/// smooth patch, but where the error box reaches over an edge onto another face it can lie
/// outside that face. Steps of a few error-box diagonals along the ray, doubling, are taken
/// until the exact classifier `inside(Vec3d)` (render space, double) agrees with the side the
/// ray goes to (inside when d is against ng): the origin stays on the ray, within the error
/// scale of the hit and within `reach`. Gives up, returning `origin`, after 2^8 boxes.
template <typename Inside>
Vec3f settleOnSide(const Vec3f& origin, const Vec3f& d, const Vec3f& ng, const Vec3f& pError,
                   float reach, Inside&& inside) {
    bool wantInside = dot(d, ng) < 0;
    if (inside(Vec3d(origin)) == wantInside) return origin;
    Vec3d dir = normalize(Vec3d(d));
    double step = length(Vec3d(pError));
    if (!(step > 0))  // no error box: one ulp of the origin's largest component
        step = double(nextFloatUp(maxComponent(abs(origin)))) - double(maxComponent(abs(origin)));
    for (int k = 0; k <= 8 && step < double(reach); ++k, step *= 2) {
        Vec3f o(Vec3d(origin) + dir * step);
        if (inside(Vec3d(o)) != wantInside) continue;
        // The first point on the right side may lie within rounding of the boundary: one more
        // step, when it is still on that side and within reach, leaves a margin.
        if (2 * step >= double(reach)) return o;
        Vec3f further(Vec3d(origin) + dir * (2 * step));
        return inside(Vec3d(further)) == wantInside ? further : o;
    }
    return origin;
}

}  // namespace glint::accel
