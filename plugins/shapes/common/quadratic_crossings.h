// SPDX-License-Identifier: Apache-2.0
// What the cylinder, the cone and the quadric family share: a ray's crossing of a shape's
// boundary as (t, part, entering), and the crossings of a ray with a quadric surface
// q(t) = a t^2 + b t + c = 0 within a chord [lo, hi] of the clipping volume, for open patches and
// for solids ({q < 0} clipped by the volume, entering and leaving through its faces).
#pragma once

#include <glint/glint.h>

#include <limits>

namespace glint::shapes {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Crossing {
    double t;       // ray parameter (the shape may shift it to a nearer origin)
    int part;       // which part of the boundary: the shape's own numbering
    bool entering;  // for solids: whether the ray enters the solid here
};

/// An open patch: the roots within the chord. q' = 2 a t + b < 0 says the ray goes from q > 0
/// into q < 0 there.
inline int patchCrossings(int roots, double a, double b, double r0, double r1, double lo, double hi,
                          int surfacePart, Crossing* out) {
    int n = 0;
    for (int k = 0; k < roots && k < 2; ++k) {
        double r = k == 0 ? r0 : r1;
        if (k == 1 && r1 == r0) break;
        if (r >= lo && r <= hi) out[n++] = {r, surfacePart, 2 * a * r + b < 0};
    }
    return n;
}

/// A solid: {q < 0} as up to two open intervals, each clipped by the chord [lo, hi] whose ends
/// are the faces loPart and hiPart. `tc` is the shift of the ray parameter, for rounding to the
/// float t a caller will see.
inline int solidCrossings(int roots, double a, double b, double c, double r0, double r1, double lo,
                          double hi, int loPart, int hiPart, int surfacePart, double tc,
                          Crossing* out) {
    double iv[2][2];
    int intervals = glint::quadraticNegativeIntervals(roots, a, b, c, r0, r1, iv);
    int n = 0;
    for (int k = 0; k < intervals; ++k) {
        double s = iv[k][0], e = iv[k][1];
        int sp = surfacePart, ep = surfacePart;
        if (lo >= s) s = lo, sp = loPart;
        if (hi <= e) e = hi, ep = hiPart;
        // An interval whose ends round to the same float t is invisible to a caller that steps
        // tMin from hit to hit: it would see the entry and never the exit.
        if (!(s < e) || float(tc + s) == float(tc + e)) continue;
        // Two intervals that touch (a ray through a cone's apex, inside on both sides of it)
        // are one for the caller: drop the leaving and entering at the shared point.
        if (n > 0 && float(tc + out[n - 1].t) == float(tc + s)) {
            out[n - 1] = {e, ep, false};
            continue;
        }
        out[n++] = {s, sp, true};
        out[n++] = {e, ep, false};
    }
    return n;
}

}  // namespace glint::shapes
