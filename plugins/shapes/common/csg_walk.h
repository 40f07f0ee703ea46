// SPDX-License-Identifier: Apache-2.0
// The robust CSG method: a walk along the ray through every operand's crossings.
//
// Each operand's crossings are walked in t order (operand.intersect with tMin = the previous
// crossing: solids report every crossing, outward normals tell entering from leaving). An
// operand's state on an interval is read from the crossing that ends it (inside iff that crossing
// is leaving), never from inside(origin): a ray spawned on a surface starts within that surface's
// rounding error, where point classification is a coin toss. Crossings of different operands
// whose t lie within their combined error bounds are applied as one group, so coincident surfaces
// (a box minus a box sharing a face, spheres touching) change the result once or not at all: no
// speckles, and no magic epsilon -- the tolerance is each hit's own error bound projected on the
// ray.
#pragma once

#include <glint/glint.h>

#include "csg_operands.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace glint::shapes {

/// One operand's walk along the ray: its ray in the operand's space and its next crossing.
struct OperandWalk {
    glint::Ray ray;
    Vec3f oError;  // rounding bound of ray.o mapped into the operand's space (0 when identity)
    bool hasNext = false;
    bool nextLeaving = false;
    float nextErrT = 0;
    glint::ShapeHit next;
    bool inside = false;  // state on the interval the walk is in
};

/// The walks of all of a node's operands, one per operand.
using OperandWalks = SmallArray<OperandWalk, 8>;

/// The operand's ray and the rounding of its origin; no crossing yet.
inline void beginWalk(const Operand& operand, const glint::Ray& ray, OperandWalk& w) {
    w.ray = operand.placement.toChild(ray);
    w.oError = operand.placement.childOriginError(ray);
}

/// The operand's next crossing after tFrom, with its t error bound: the hit's error box (and the
/// rounding of the ray's origin into the operand's space) seen along the ray, the larger of its
/// projection sum |e_i d_i| / |d|^2 and the shift of the crossing when the surface moves across
/// the box, plus gamma(3) |t| for the rounding of t to float, of the direction into the
/// operand's space, and the double-precision solve (each at most about one eps |t|).
inline void advance(const Operand& operand, OperandWalk& w, float tFrom) {
    w.hasNext = operand.intersect(w.ray, tFrom, std::numeric_limits<float>::infinity(), &w.next);
    // An operand breaking the strictly-increasing contract would stall the walk: treat it as
    // having no further crossings.
    if (w.hasNext && !(w.next.t > tFrom)) w.hasNext = false;
    if (!w.hasNext) return;
    w.nextLeaving = glint::dot(w.ray.d, w.next.ng) > 0;
    double num = 0, dd = 0, across = 0, nd = 0;
    for (int i = 0; i < 3; ++i) {
        double di = w.ray.d[i], ei = double(w.next.pError[i]) + double(w.oError[i]);
        num += ei * std::abs(di);
        dd += di * di;
        across += ei * std::abs(double(w.next.ng[i]));
        nd += di * double(w.next.ng[i]);
    }
    // The surface may lie anywhere in the box: moved across it by `across`, the crossing moves
    // along the ray by across / |n . d|, which grows without bound at grazing incidence (two
    // coincident spheres seen edge-on).
    double alongRay = dd > 0 ? num / dd : 0;
    if (nd != 0 && dd > 0) {
        // ... though a curved surface moved by `across` shifts a near-tangent crossing only by
        // about its sag, sqrt(2 r across), however small |n . d| gets.
        double grazing = across / std::abs(nd);
        double r = double(w.next.curvatureRadius);
        if (r < std::numeric_limits<double>::infinity())
            grazing = std::min(grazing, (std::sqrt(2 * r * across) + across) / std::sqrt(dd));
        alongRay = std::max(alongRay, grazing);
    }
    double e = alongRay + double(glint::gamma(3)) * double(std::abs(w.next.t));
    w.nextErrT = glint::nextFloatUp(float(e));
}

/// The state past tMin of an operand the ray never crosses again.
inline bool stateWithoutCrossings(const Operand& operand, const OperandWalk& w, float tMin) {
    if (operand.shape->bounded()) return false;
    // Any point past tMin will do: the state is constant there. In double, so that it cannot
    // round back onto the surface at tMin.
    double t = double(tMin) + std::max(1.0, std::abs(double(tMin)));
    return operand.shape->inside(Vec3d(w.ray.o) + Vec3d(w.ray.d) * t);
}

/// An operand whose crossings are exhausted keeps its state for the rest of the ray; some states
/// fix the result for good (Rule::fixesResult): nothing further can be hit.
inline bool settled(const Rule& rule, size_t operands, OperandWalks& w) {
    bool allDone = true;
    for (size_t i = 0; i < operands; ++i) {
        if (w[i].hasNext) {
            allDone = false;
            continue;
        }
        if (rule.fixesResult(i, w[i].inside)) return true;
    }
    return allDone;
}

/// Each operand's state at tMin and its first crossing after it, and the result there; false
/// when the result is empty (or fixed) from tMin on.
inline bool startWalk(const Rule& rule, const std::vector<Operand>& operands, const glint::Ray& ray,
                      float tMin, float tMax, OperandWalks& w, bool* result) {
    const size_t n = operands.size();
    // The state before an operand's first crossing after tMin is what that crossing leaves.
    // Without one, a bounded solid is outside (no ray ends inside it), and an unbounded one (a
    // half-space the ray runs parallel to or has already crossed) is classified at a point well
    // past tMin: tMin itself may be on its surface (the previous hit, or a spawned ray's origin),
    // where inside() is a coin toss.
    for (size_t i = 0; i < n; ++i) {
        const Operand& operand = operands[i];
        beginWalk(operand, ray, w[i]);
        advance(operand, w[i], tMin);
        w[i].inside = w[i].hasNext ? w[i].nextLeaving : stateWithoutCrossings(operand, w[i], tMin);
        // Outside the minuend (or one operand of an intersection) until tMax or for good: the
        // result is empty there, and the remaining operands need not be walked at all (the common
        // case of a ray that misses, and of Embree narrowing tMax).
        if (rule.containsResult(i) && !w[i].inside && !(w[i].hasNext && w[i].next.t < tMax))
            return false;
    }
    if (settled(rule, n, w)) return false;

    *result = rule.combine([&](size_t i) { return w[i].inside; });
    return true;
}

/// Walks on from the states in `w` (the result there in *result) to the first group of
/// crossings in (tMin, tMax) that changes the result, and gives the operand and its own
/// (operand-space) hit to report; *result and `w` are then the states just past the group.
/// False when the result does not change before tMax.
inline bool nextResultCrossing(const Rule& rule, const std::vector<Operand>& operands, float tMin,
                               float tMax, OperandWalks& w, bool* result, size_t* operand,
                               glint::ShapeHit* operandHit) {
    // A crossing that may become the reported hit.
    struct Candidate {
        bool valid = false;
        size_t operand = 0;
        glint::ShapeHit hit;
    };
    const size_t n = operands.size();
    for (;;) {
        // The earliest pending crossing opens a group.
        size_t k = n;
        for (size_t i = 0; i < n; ++i)
            if (w[i].hasNext && (k == n || w[i].next.t < w[k].next.t)) k = i;
        if (k == n || !(w[k].next.t < tMax)) return false;
        float lo = w[k].next.t - w[k].nextErrT, hi = w[k].next.t + w[k].nextErrT;
        Candidate entering, leaving;
        for (;;) {
            OperandWalk& wk = w[k];
            // Record the crossing as the hit to report if the group turns out to enter (or leave)
            // the result: its normal, as the result sees it, must agree.
            bool outward = wk.nextLeaving != rule.subtracted(k);
            Candidate& cand = outward ? leaving : entering;
            if (!cand.valid && wk.next.t < tMax) cand = {true, k, wk.next};
            bool wasLeaving = wk.nextLeaving;
            advance(operands[k], wk, wk.next.t);
            // Bounded solids are outside beyond their last crossing, whatever a grazing
            // (near-tangent) last crossing's normal says.
            wk.inside =
                wk.hasNext ? wk.nextLeaving : (operands[k].shape->bounded() ? false : !wasLeaving);
            // The next member: any pending crossing whose error interval reaches the group's.
            k = n;
            for (size_t i = 0; i < n; ++i)
                if (w[i].hasNext && w[i].next.t - w[i].nextErrT <= hi &&
                    (k == n || w[i].next.t < w[k].next.t))
                    k = i;
            if (k == n) break;
            lo = std::min(lo, w[k].next.t - w[k].nextErrT);
            hi = std::max(hi, w[k].next.t + w[k].nextErrT);
        }
        bool after = rule.combine([&](size_t i) { return w[i].inside; });
        // A group whose error interval reaches back to tMin is the surface the ray starts on (a
        // spawned ray), or the rest of a group a previous call reported at tMin: it sets the
        // state but is no new crossing.
        if (after != *result && lo > tMin) {
            const Candidate& cand = after ? entering : leaving;
            if (!cand.valid) return false;  // only crossings at or beyond tMax agree
            *operand = cand.operand;
            *operandHit = cand.hit;
            *result = after;
            return true;
        }
        *result = after;
        if (settled(rule, n, w)) return false;
    }
}

}  // namespace glint::shapes
