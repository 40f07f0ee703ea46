// SPDX-License-Identifier: Apache-2.0
// The textbook CSG method ("method": "naive"), kept so that the stability suite can show what
// the walk of csg_walk.h buys.
#pragma once

#include <glint/glint.h>

#include "csg_operands.h"
#include "csg_walk.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace glint::shapes {

/// Roth's classification (1982): each operand's state at the ray origin from inside(origin),
/// toggled at each of its crossings in t order, one crossing at a time; the first crossing in
/// (tMin, tMax) that changes the result is the hit, given as its operand and its own
/// (operand-space) hit. A ray starting on a surface (every spawned ray) or coincident faces
/// break it.
inline bool naiveResultCrossing(const Rule& rule, const std::vector<Operand>& operands,
                                const glint::Ray& ray, float tMin, float tMax, size_t* operand,
                                glint::ShapeHit* operandHit) {
    const size_t n = operands.size();
    OperandWalks w(n);
    float tStart = std::min(tMin, 0.f);
    for (size_t i = 0; i < n; ++i) {
        const Operand& op = operands[i];
        beginWalk(op, ray, w[i]);
        w[i].inside = op.shape->inside(Vec3d(w[i].ray.o));
        w[i].hasNext =
            op.intersect(w[i].ray, tStart, std::numeric_limits<float>::infinity(), &w[i].next);
    }
    bool result = rule.combine([&](size_t i) { return w[i].inside; });
    for (;;) {
        size_t k = n;
        for (size_t i = 0; i < n; ++i)
            if (w[i].hasNext && (k == n || w[i].next.t < w[k].next.t)) k = i;
        if (k == n || !(w[k].next.t < tMax)) return false;
        OperandWalk& wk = w[k];
        wk.inside = !wk.inside;
        bool after = rule.combine([&](size_t i) { return w[i].inside; });
        if (after != result && wk.next.t > tMin) {
            *operand = k;
            *operandHit = wk.next;
            return true;
        }
        result = after;
        wk.hasNext = operands[k].intersect(wk.ray, wk.next.t,
                                           std::numeric_limits<float>::infinity(), &wk.next);
    }
}

}  // namespace glint::shapes
