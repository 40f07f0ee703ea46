// SPDX-License-Identifier: Apache-2.0
// The box of an intersection of half-spaces dot(n, p) < d, when they enclose a bounded polytope
// (POV-Ray's polyhedra: a tetrahedron is an intersection of four planes, each unbounded alone).
// Bounded means no direction c has dot(n_k, c) <= 0 for every k; such a direction, if there is
// one, can be taken along an edge of that cone, n_i x n_j for a pair of non-parallel normals (or,
// when the normals all lie in one plane, that plane's normal: again a cross product of two of
// them). The box is that of the vertices, each the solution of three planes' equations that lies
// within the others, widened by its error bound; the test counts doubtful directions as
// unbounded and doubtful vertices as inside, so a box it gives always holds the polytope.
#pragma once

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace glint::shapes {

struct HalfSpace {
    Vec3d n;
    double d;  // the half-space is dot(n, p) < d
};

/// The box of the polytope the half-spaces enclose, in *lo and *hi; false when it is unbounded
/// (or there are too many half-spaces to enumerate: over 64). An empty polytope gives a box of
/// one point.
inline bool polytopeBounds(const std::vector<HalfSpace>& hs, Vec3d* lo, Vec3d* hi) {
    size_t n = hs.size();
    if (n < 4 || n > 64) return false;  // fewer than four half-spaces never enclose a polytope
    bool spanning = false;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j) {
            Vec3d c = cross(hs[i].n, hs[j].n);
            double cl = length(c), scale = length(hs[i].n) * length(hs[j].n);
            if (!(cl > gammaD(4) * scale)) continue;  // parallel, to rounding
            spanning = true;
            for (double sign : {1.0, -1.0}) {
                bool inCone = true;
                for (size_t k = 0; k < n && inCone; ++k)
                    inCone = sign * dot(hs[k].n, c) <= gammaD(8) * length(hs[k].n) * cl;
                if (inCone) return false;
            }
        }
    if (!spanning) return false;
    bool any = false;
    for (size_t i = 0; i < n; ++i)
        for (size_t j = i + 1; j < n; ++j)
            for (size_t k = j + 1; k < n; ++k) {
                const HalfSpace &a = hs[i], &b = hs[j], &c = hs[k];
                Vec3d bc = cross(b.n, c.n), ca = cross(c.n, a.n), ab = cross(a.n, b.n);
                double det = dot(a.n, bc);
                double scale = length(a.n) * length(b.n) * length(c.n);
                if (!(std::abs(det) > gammaD(8) * scale)) continue;
                Vec3d v = (bc * a.d + ca * b.d + ab * c.d) / det;
                // A posteriori: the exact vertex v* has A (v* - v) = -r, so |v* - v| is at most
                // |A^-1| (|r| + its rounding), and |A^-1| at most the cofactors' norms over
                // |det| (Cramer).
                double residual = 0, rounding = 0;
                for (const HalfSpace* h : {&a, &b, &c}) {
                    residual = std::max(residual, std::abs(dot(h->n, v) - h->d));
                    rounding =
                        std::max(rounding, gammaD(4) * (length(h->n) * length(v) + std::abs(h->d)));
                }
                double inverse = (length(bc) + length(ca) + length(ab)) / std::abs(det);
                double e = (1 + gammaD(8)) * inverse * (residual + rounding);
                if (!std::isfinite(e)) continue;
                bool within = true;
                for (size_t m = 0; m < n && within; ++m) {
                    const HalfSpace& h = hs[m];
                    double nl = length(h.n);
                    within =
                        dot(h.n, v) - h.d <= nl * e + gammaD(4) * (nl * length(v) + std::abs(h.d));
                }
                if (!within) continue;
                Vec3d grow{e, e, e};
                grow += abs(v) * gammaD(2);
                if (!any) {
                    *lo = v - grow;
                    *hi = v + grow;
                    any = true;
                    continue;
                }
                *lo = min(*lo, v - grow);
                *hi = max(*hi, v + grow);
            }
    if (!any) *lo = *hi = Vec3d{0, 0, 0};
    return true;
}

}  // namespace glint::shapes
