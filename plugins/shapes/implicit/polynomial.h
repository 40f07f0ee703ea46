// SPDX-License-Identifier: Apache-2.0
// Polynomial f (the heart, Barth's sextic, any expression of + - * and integer powers): its
// degree, and along a ray its coefficients in t, which the tape yields when evaluated on
// truncated power series. Their real roots are isolated in bracketing.h (isolateRoots).
#pragma once

#include "bracketing.h"
#include "tape.h"

#include <glint/math.h>

#include <algorithm>
#include <array>
#include <vector>

namespace glint::implicit {

/// The degree of f as a polynomial in x, y, z, or -1 when the tape is not one (or exceeds
/// kMaxPolynomialDegree).
inline int polynomialDegree(const Tape& tape) {
    std::vector<int> deg(tape.code.size(), -1);
    for (size_t i = 0; i < tape.code.size(); ++i) {
        const Instr& in = tape.code[i];
        auto a = [&] { return deg[size_t(in.a)]; };
        auto b = [&] { return deg[size_t(in.b)]; };
        int d = -1;
        switch (in.op) {
            case Op::Const:
                d = 0;
                break;
            case Op::X:
            case Op::Y:
            case Op::Z:
                d = 1;
                break;
            case Op::Neg:
                d = a();
                break;
            case Op::Add:
            case Op::Sub:
                d = (a() < 0 || b() < 0) ? -1 : std::max(a(), b());
                break;
            case Op::Mul:
                d = (a() < 0 || b() < 0) ? -1 : a() + b();
                break;
            case Op::Div:
                d = (b() == 0) ? a() : -1;
                break;
            case Op::PowInt:
                d = (in.n >= 0 && a() >= 0) ? a() * in.n : -1;
                break;
            default:
                d = -1;
        }
        if (d > kMaxPolynomialDegree) d = -1;
        deg[i] = d;
    }
    return tape.code.empty() ? -1 : deg.back();
}

/// A polynomial in s, coefficient i of s^i. Only c[0] to c[degree] are meaningful: the
/// coefficients above are not kept at zero, so that building a quartic's series touches five
/// of them, not all seventeen (pawns.pov's quartics spent half the render zeroing and adding
/// the rest).
struct Series {
    std::array<double, kMaxPolynomialDegree + 1> c;
    int degree;
    /// Coefficient k, zero above the degree.
    double at(int k) const { return k <= degree ? c[size_t(k)] : 0.0; }
};

/// The coefficients of f(o + s d) in s. Only for tapes with polynomialDegree >= 0.
inline Series seriesAlongRay(const Tape& tape, const Vec3d& o, const Vec3d& d) {
    thread_local std::vector<Series> regs;
    if (regs.size() < tape.code.size()) regs.resize(tape.code.size());
    auto constant = [](double v) {
        Series s;
        s.c[0] = v;
        s.degree = 0;
        return s;
    };
    auto mul = [](const Series& a, const Series& b) {
        Series r;
        r.degree = std::min(a.degree + b.degree, kMaxPolynomialDegree);
        for (int k = 0; k <= r.degree; ++k) r.c[size_t(k)] = 0;
        for (int i = 0; i <= a.degree; ++i)
            for (int j = 0; j <= b.degree && i + j <= kMaxPolynomialDegree; ++j)
                r.c[size_t(i) + size_t(j)] += a.c[size_t(i)] * b.c[size_t(j)];
        return r;
    };
    for (size_t i = 0; i < tape.code.size(); ++i) {
        const Instr& in = tape.code[i];
        Series& r = regs[i];
        switch (in.op) {
            case Op::Const:
                r = constant(in.k);
                break;
            case Op::X:
            case Op::Y:
            case Op::Z: {
                int axis = in.op == Op::X ? 0 : in.op == Op::Y ? 1 : 2;
                r = constant(o[axis]);
                r.c[1] = d[axis];
                r.degree = 1;
                break;
            }
            case Op::Neg: {
                const Series& a = regs[size_t(in.a)];
                r.degree = a.degree;
                for (int k = 0; k <= a.degree; ++k) r.c[size_t(k)] = -a.c[size_t(k)];
                break;
            }
            case Op::Add:
            case Op::Sub: {
                const Series &a = regs[size_t(in.a)], &b = regs[size_t(in.b)];
                double sign = in.op == Op::Add ? 1 : -1;
                r.degree = std::max(a.degree, b.degree);
                for (int k = 0; k <= r.degree; ++k) r.c[size_t(k)] = a.at(k) + sign * b.at(k);
                break;
            }
            case Op::Mul:
                r = mul(regs[size_t(in.a)], regs[size_t(in.b)]);
                break;
            case Op::Div: {
                const Series& a = regs[size_t(in.a)];
                double q = regs[size_t(in.b)].c[0];
                r.degree = a.degree;
                for (int k = 0; k <= a.degree; ++k) r.c[size_t(k)] = a.c[size_t(k)] / q;
                break;
            }
            case Op::PowInt: {
                Series p = constant(1);
                const Series base = regs[size_t(in.a)];
                for (int k = 0; k < in.n; ++k) p = mul(p, base);
                r = p;
                break;
            }
            default:
                r = constant(0);
                break;  // not reached for polynomial tapes
        }
    }
    Series out = regs[tape.code.size() - 1];
    while (out.degree > 0 && out.c[size_t(out.degree)] == 0) --out.degree;
    return out;
}

}  // namespace glint::implicit
