// SPDX-License-Identifier: Apache-2.0
#include "limit_intersector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint::shapes::subdiv {

namespace {

// Cells per side of a patch's coarse dicing: the starts Newton's method begins from. A ray that
// crosses a cell's two triangles starts there; one that crosses none, or from whose crossings
// Newton finds no root (near a silhouette, where the dicing is inside the surface), starts at
// the grid point nearest to it. At 4 cells a side some rays grazing a cube's silhouette found
// no root that Embree's dicing had; at 8 none did (SubdivLimit.SilhouettesAgree...).
constexpr int kStartCells = 8;
constexpr int kStartPoints = (kStartCells + 1) * (kStartCells + 1);
// Newton converges quadratically from a start within a cell of a simple root; a start that has
// not reached the rounding level in this many steps is taken to diverge.
constexpr int kMaxNewtonSteps = 24;
// Weights of a regular boundary patch fold phantom points into the points inside (2 a - b, in
// each direction): sum |w_i| is at most 3 * 3 there, and 1 elsewhere (convex weights).
constexpr double kMaxWeightSum = 9;

// Where the ray crosses triangle (a, b, c), as t and barycentrics of b and c (Moller-Trumbore in
// double); false when it misses or runs parallel.
bool crossTriangle(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c,
                   double* t, double* b1, double* b2) {
    const Vec3d e1 = b - a, e2 = c - a;
    const Vec3d pv = cross(d, e2);
    const double det = dot(e1, pv);
    if (det == 0) return false;
    const Vec3d tv = o - a;
    *b1 = dot(tv, pv) / det;
    const Vec3d qv = cross(tv, e1);
    *b2 = dot(d, qv) / det;
    *t = dot(e2, qv) / det;
    return *b1 >= 0 && *b2 >= 0 && *b1 + *b2 <= 1;
}

float roundUp(double v) {
    float f = float(v);
    return double(f) < v ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

LimitIntersector::LimitIntersector(std::unique_ptr<const LimitSurface> surface)
    : surface_(std::move(surface)) {
    starts_.reserve(surface_->patchCount() * kStartPoints);
    for (size_t i = 0; i < surface_->patchCount(); ++i) {
        const LimitSurface::Patch& p = surface_->patch(i);
        const double h = p.size / kStartCells;
        for (int b = 0; b <= kStartCells; ++b)
            for (int a = 0; a <= kStartCells; ++a)
                starts_.push_back(surface_->evaluate(i, p.u0 + a * h, p.v0 + b * h).p);
    }
}

Bounds3f LimitIntersector::bounds(uint32_t patch) const {
    const LimitSurface::Patch& p = surface_->patch(patch);
    // The hit points' error boxes too: rounding of the evaluation and of the conversion to float.
    const double largest = std::max(maxComponent(abs(p.lower)), maxComponent(abs(p.upper)));
    const double margin =
        surface_->errorBound(kMaxWeightSum * largest) + 2 * kMachineEpsilon * largest;
    Bounds3f b;
    for (int k = 0; k < 3; ++k) {
        b.lower[k] = -roundUp(-(p.lower[k] - margin));
        b.upper[k] = roundUp(p.upper[k] + margin);
    }
    return b;
}

bool LimitIntersector::newton(uint32_t patch, const Vec3d& o, const Vec3d& d, Solution s,
                              Solution* out) const {
    const LimitSurface::Patch& p = surface_->patch(patch);
    for (int step = 0; step < kMaxNewtonSteps; ++step) {
        // Beyond a whole patch outside its domain the iteration is after another patch's root
        // (or none), and the basis is extrapolated.
        if (s.u < p.u0 - p.size || s.u > p.u0 + 2 * p.size || s.v < p.v0 - p.size ||
            s.v > p.v0 + 2 * p.size)
            return false;
        const LimitSurface::Eval e = surface_->evaluate(patch, s.u, s.v);
        const Vec3d f = o + d * s.t - e.p;
        const double tolerance =
            surface_->errorBound(e.magnitude) +
            gammaD(3) * (maxComponent(abs(o)) + std::abs(s.t) * maxComponent(abs(d)));
        if (maxComponent(abs(f)) <= tolerance) {
            // Converged: (u, v) is known to within the residual over the smallest stretch of
            // (u, v) onto the surface (the least singular value of [S_u S_v]), so a root on the
            // patch's edge that rounding put just outside belongs to it (its neighbour may put
            // it outside too).
            const double E = dot(e.du, e.du), F = dot(e.du, e.dv), G = dot(e.dv, e.dv);
            const double least = (E + G) / 2 - std::sqrt((E - G) * (E - G) / 4 + F * F);
            const double slack = least > 0 ? tolerance / std::sqrt(least) : 0;
            if (s.u < p.u0 - slack || s.u > p.u0 + p.size + slack || s.v < p.v0 - slack ||
                s.v > p.v0 + p.size + slack)
                return false;
            s.u = std::clamp(s.u, p.u0, p.u0 + p.size);
            s.v = std::clamp(s.v, p.v0, p.v0 + p.size);
            *out = s;
            return true;
        }
        // J (dt, du, dv) = -f with J = [d, -S_u, -S_v], by Cramer's rule.
        const Vec3d a = d, b = -e.du, c = -e.dv;
        const double det = dot(a, cross(b, c));
        if (det == 0 || !std::isfinite(det)) return false;
        const Vec3d r = -f;
        const double dt = dot(r, cross(b, c)) / det;
        const double du = dot(a, cross(r, c)) / det;
        const double dv = dot(a, cross(b, r)) / det;
        s = {s.t + dt, s.u + du, s.v + dv};
        if (!std::isfinite(s.t) || !std::isfinite(s.u) || !std::isfinite(s.v)) return false;
    }
    return false;
}

bool LimitIntersector::intersect(uint32_t patch, const Ray& ray, float tMin, float tMax,
                                 ShapeHit* hit) const {
    const LimitSurface::Patch& p = surface_->patch(patch);
    const Vec3d o(ray.o), d(ray.d);
    const Vec3d* grid = &starts_[size_t(patch) * kStartPoints];
    auto point = [&](int a, int b) { return grid[b * (kStartCells + 1) + a]; };
    const double h = p.size / kStartCells;
    bool found = false;
    Solution best{double(tMax), 0, 0};
    auto tryStart = [&](Solution start) {
        Solution s{};
        if (!newton(patch, o, d, start, &s)) return;
        if (s.t > double(tMin) && s.t < best.t) {
            best = s;
            found = true;
        }
    };
    for (int b = 0; b < kStartCells; ++b)
        for (int a = 0; a < kStartCells; ++a) {
            const Vec3d c00 = point(a, b), c10 = point(a + 1, b), c11 = point(a + 1, b + 1),
                        c01 = point(a, b + 1);
            const double u = p.u0 + a * h, v = p.v0 + b * h;
            double t = 0, b1 = 0, b2 = 0;
            if (crossTriangle(o, d, c00, c10, c11, &t, &b1, &b2)) {
                tryStart({t, u + (b1 + b2) * h, v + b2 * h});
            }
            if (crossTriangle(o, d, c00, c11, c01, &t, &b1, &b2)) {
                tryStart({t, u + b1 * h, v + (b1 + b2) * h});
            }
        }
    if (!found) {
        // The grid point nearest the ray's line, at its closest approach: a ray grazing the
        // patch may cross the surface but not its dicing, or cross the dicing far from where
        // it meets the surface.
        const double dd = dot(d, d);
        double nearest = std::numeric_limits<double>::infinity();
        Solution start{};
        for (int b = 0; b <= kStartCells; ++b)
            for (int a = 0; a <= kStartCells; ++a) {
                const double t = dot(point(a, b) - o, d) / dd;
                const double dist = length(o + d * t - point(a, b));
                if (dist < nearest) {
                    nearest = dist;
                    start = {t, p.u0 + a * h, p.v0 + b * h};
                }
            }
        tryStart(start);
    }
    if (!found) return false;

    const LimitSurface::Eval e = surface_->evaluate(patch, best.u, best.v);
    Vec3d n = cross(e.du, e.dv);
    const double len = length(n);
    if (!(len > 0)) return false;  // no tangent plane: the start's neighbour patch takes it
    n = n / len;
    hit->t = float(best.t);
    hit->p = Vec3f(e.p);
    const double err = surface_->errorBound(e.magnitude);
    for (int k = 0; k < 3; ++k)
        hit->pError[k] = roundUp(err + 2 * kMachineEpsilon * std::abs(e.p[k]));
    hit->ng = hit->ns = Vec3f(n);
    hit->uv = {float(best.u), float(best.v)};
    hit->dpdu = Vec3f(e.du);
    hit->dpdv = Vec3f(e.dv);
    const double k = largestCurvature(e);
    if (k > 0) hit->curvatureRadius = float(1 / k);
    return true;
}

}  // namespace glint::shapes::subdiv
