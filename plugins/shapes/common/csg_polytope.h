// SPDX-License-Identifier: Apache-2.0
// The fast path of an intersection whose operands are all half-spaces (POV-Ray's polyhedra:
// shapes2.inc's dodecahedron is twelve planes): a convex polytope, which a ray crosses at most
// twice. Clipping the ray against every face in one pass (Kay and Kajiya's slabs) gives the
// entry, the last entering crossing, and the exit, the first leaving one; the general walk of
// csg_walk.h reaches the same answer through a virtual intersect, an error bound and a sort per
// operand.
//
// Each crossing is computed in double in the node's space, with a bound on its t (the face's
// coefficients carried through the operand's placement and the ray's dot products, each with
// its rounding). The fast path answers only when its answer is the walk's: the crossing it
// reports has an error interval that overlaps no other crossing's nor tMin nor tMax, so that
// the walk would find it alone in its group and report it too. Anything closer (a ray through an
// edge or a vertex, along a face, ending at a face, starting on one) is left to the walk. The
// reported hit is then the operand's own, as the walk reports it, so images are unchanged.
#pragma once

#include <glint/glint.h>

#include "csg_operands.h"
#include "halfspace_bounds.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace glint::shapes {

/// A face dot(n, p) < d in the node's space, with bounds on the rounding of n and d from the
/// operand's plane and placement, and the sizes of the placement the walk's error bound grows
/// with (clipToPolytope).
struct PolytopeFace {
    Vec3d n, nAbs, nError;
    double d = 0, dError = 0;
    Vec3d columns;     // sum_i |C_ij|: how a node-space point's size grows in the operand's space
    double shift = 0;  // sum_i |c_i|, the translation's part of it
};

/// The face of an operand's half-space dot(nc, q) < dc: with q = C p + c (C, c the operand's
/// childFromParent), dot(C^T nc, p) < dc - dot(nc, c). Each component of C^T nc is three
/// products and two sums, gammaD(3) of sum |C_ij nc_i|; d three products and three sums.
inline PolytopeFace polytopeFace(const Vec3d& nc, double dc, const Placement& placement) {
    const auto& m = placement.childFromParent().matrix().m;
    PolytopeFace f;
    for (int j = 0; j < 3; ++j) {
        f.n[j] = m[0][j] * nc.x + m[1][j] * nc.y + m[2][j] * nc.z;
        f.nError[j] = gammaD(3) * (std::abs(m[0][j] * nc.x) + std::abs(m[1][j] * nc.y) +
                                   std::abs(m[2][j] * nc.z));
        f.columns[j] = std::abs(m[0][j]) + std::abs(m[1][j]) + std::abs(m[2][j]);
    }
    f.d = dc - (nc.x * m[0][3] + nc.y * m[1][3] + nc.z * m[2][3]);
    f.dError = gammaD(4) * (std::abs(dc) + std::abs(nc.x * m[0][3]) + std::abs(nc.y * m[1][3]) +
                            std::abs(nc.z * m[2][3]));
    f.shift = std::abs(m[0][3]) + std::abs(m[1][3]) + std::abs(m[2][3]);
    f.nAbs = abs(f.n);
    return f;
}

/// The faces of a node whose operands are all half-spaces of one primitive each, bounding a
/// polytope; empty otherwise.
inline std::vector<PolytopeFace> polytopeFaces(const std::vector<Operand>& operands) {
    std::vector<PolytopeFace> faces;
    std::vector<HalfSpace> halfSpaces;
    for (const Operand& op : operands) {
        Vec3d n;
        double d;
        if (op.shape->primitiveCount() != 1 || !op.shape->halfSpace(&n, &d)) return {};
        faces.push_back(polytopeFace(n, d, op.placement));
        halfSpaces.push_back({faces.back().n, faces.back().d});
    }
    Vec3d lo, hi;
    if (!polytopeBounds(halfSpaces, &lo, &hi)) return {};
    return faces;
}

/// What the slabs say of a ray.
enum class PolytopeAnswer {
    Miss,       // no crossing of the polytope's surface in (tMin, tMax)
    Hit,        // the crossing of face *face, alone within its error interval
    Undecided,  // too close to call: the walk decides
};

/// The crossing of the ray with the polytope's surface in (tMin, tMax), if the slabs can tell
/// it apart from every other crossing and from tMin and tMax.
inline PolytopeAnswer clipToPolytope(const std::vector<PolytopeFace>& faces, const Ray& ray,
                                     float tMin, float tMax, size_t* face) {
    const Vec3d o(ray.o), d(ray.d), oAbs = abs(o), dAbs = abs(d);
    // t_k = -s_k / nd_k with s_k = dot(n_k, o) - d_k and nd_k = dot(n_k, d): each sum
    // carries its own rounding (gammaD(4), gammaD(3) of the magnitudes) and the face's. The
    // bound on t is first order in both over |nd_k| less its error (which must then be positive:
    // a ray nearly parallel to a face is undecided), the division and the rounding of t to a
    // float hit (and of a caller's next tMin to it) on top.
    //
    // The walk groups crossings by a wider, float-sized bound (csg_walk.h's advance): the hit's
    // error box e (the plane's: half an ulp of the operand-space point p_c, and the double
    // solve's, far below; the origin's rounding into the operand's space: gamma(3) of its size)
    // over |n . d|, at most |e|_1 / |nd_k| for the unit operand-space normal. With p_c = C p + c,
    // |e|_1 <= gamma(1) (sum_j columns_j |p_j| + shift) + gamma(3) (the same of o), and p is o +
    // t d to within its rounding: gamma(2) and gamma(4) cover the double terms. Adding it, each
    // interval holds the walk's, so a crossing alone in its interval is alone in the walk's
    // group, and one whose interval reaches tMin the walk would find reaching back to tMin too,
    // or the crossing the ray's origin is off the surface by less than rounding (a spawned ray's
    // own surface).
    constexpr size_t none = std::numeric_limits<size_t>::max();
    size_t in = none, out = none;
    double tIn = -std::numeric_limits<double>::infinity(), eIn = 0;
    double tOut = std::numeric_limits<double>::infinity(), eOut = 0;
    // The crossings, kept for the isolation test below (a polytope has at most 64 faces).
    double ts[64], es[64];
    const size_t n = faces.size();
    for (size_t k = 0; k < n; ++k) {
        const PolytopeFace& f = faces[k];
        const double nd = dot(f.n, d), s = dot(f.n, o) - f.d;
        const double ndError = gammaD(3) * dot(f.nAbs, dAbs) + dot(f.nError, dAbs);
        const double sError =
            gammaD(4) * (dot(f.nAbs, oAbs) + std::abs(f.d)) + dot(f.nError, oAbs) + f.dError;
        const double margin = std::abs(nd) - ndError;
        if (!(margin > 0)) return PolytopeAnswer::Undecided;
        const double t = -s / nd;
        const double shift = f.shift;
        const double walk =
            (double(gamma(2)) * (dot(f.columns, oAbs + dAbs * std::abs(t)) + shift) +
             double(gamma(4)) * (dot(f.columns, oAbs) + shift)) /
            margin;
        const double e = (1 + gammaD(3)) * (sError + std::abs(t) * ndError) / margin + walk +
                         (gammaD(1) + double(gamma(3))) * std::abs(t);
        ts[k] = t;
        es[k] = e;
        // Most rays that reach the polytope's box miss it, and one face can tell: a face the
        // ray leaves at or before tMin, or enters at or after tMax, keeps it outside over the
        // whole range, and so do an entry and an exit the wrong way round.
        if (nd < 0) {
            if (t - e >= double(tMax)) return PolytopeAnswer::Miss;
            if (t > tIn) tIn = t, eIn = e, in = k;
        } else {
            if (t - e <= double(tMin)) return PolytopeAnswer::Miss;
            if (t < tOut) tOut = t, eOut = e, out = k;
        }
        if (tIn - eIn > tOut + eOut) return PolytopeAnswer::Miss;
    }
    if (out == none) return PolytopeAnswer::Undecided;  // unbounded: never for a polytope
    if (in != none && tIn + eIn >= tOut - eOut)
        return tIn - eIn > tOut + eOut ? PolytopeAnswer::Miss : PolytopeAnswer::Undecided;
    // Entering ahead of tMin: the entry is the crossing; else the ray starts inside (or on an
    // entering face, which a crossing reaching back to tMin only sets the state of).
    const bool entering = in != none && tIn - eIn > double(tMin);
    const size_t k = entering ? in : out;
    const double t = entering ? tIn : tOut, e = entering ? eIn : eOut;
    if (t - e >= double(tMax)) return PolytopeAnswer::Miss;
    if (t + e >= double(tMax)) return PolytopeAnswer::Undecided;
    for (size_t j = 0; j < n; ++j)
        if (j != k && std::abs(ts[j] - t) <= es[j] + e) return PolytopeAnswer::Undecided;
    *face = k;
    return PolytopeAnswer::Hit;
}

}  // namespace glint::shapes
