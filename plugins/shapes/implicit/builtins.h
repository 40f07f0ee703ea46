// SPDX-License-Identifier: Apache-2.0
// The implicit shape's built-in functions, written as expressions in the function syntax
// (parser.h) with their parameters substituted, so that they are compiled, differentiated and
// enclosed by the same tape as any user expression.
#pragma once

#include "ops.h"

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glint::implicit {

/// The parameters a built-in may take (which ones it takes: builtinUses).
struct BuiltinParams {
    double radius = 1, majorRadius = 1, minorRadius = 0.25, period = 1, smoothness = 0.25;
    double amplitude = 0.25, frequency = 4;
    double exponentE = 1, exponentN = 1;
    std::vector<Vec3d> centers;
    std::vector<double> radii, strengths;
    // The sdf built-in's other primitives (its spheres are centers and radii).
    std::vector<Vec3d> boxCenters, boxHalfSizes;
    double boxRounding = 0;
    std::vector<Vec3d> capsuleStarts, capsuleEnds;
    std::vector<double> capsuleRadii;
    std::vector<Vec3d> torusCenters;
    std::vector<double> torusMajorRadii, torusMinorRadii;
};

/// The sdf built-in's parameters besides centers, radii and smoothness.
inline const char* const kSdfPrimitiveParams[] = {
    "box_centers",   "box_half_sizes", "box_rounding",      "capsule_starts",   "capsule_ends",
    "capsule_radii", "torus_centers",  "torus_major_radii", "torus_minor_radii"};

struct BuiltinFunction {
    std::string expression;
    /// A bound on |grad f| everywhere (infinity when the function has none that is useful):
    /// distance functions have 1.
    double lipschitz = std::numeric_limits<double>::infinity();
    /// The solid is where the function is *above* the threshold (POV-Ray's blob: the field
    /// exceeds it): the expression is then the negated field, compared with -threshold.
    bool solidAbove = false;
    /// f is convex, so along any ray it has at most two roots (Method::Convex).
    bool convex = false;
    /// User functions the expression calls (declared before it is parsed).
    std::vector<std::string> functions;
};

inline const char* const kBuiltinNames[] = {"sphere", "torus", "gyroid", "superellipsoid", "blob",
                                            "sdf",    "heart", "barth",  "noise"};

/// Whether the built-in `name` reads the parameter `param` (one of BuiltinParams' members, by
/// its scene name).
inline bool builtinUses(const std::string& name, const std::string& param) {
    if (param == "radius") return name == "sphere" || name == "noise";
    if (param == "amplitude" || param == "frequency") return name == "noise";
    if (param == "major_radius" || param == "minor_radius") return name == "torus";
    if (param == "period") return name == "gyroid";
    if (param == "exponents") return name == "superellipsoid";
    if (param == "centers" || param == "radii") return name == "blob" || name == "sdf";
    if (param == "strengths") return name == "blob";
    if (param == "smoothness") return name == "sdf";
    for (const char* sdfParam : kSdfPrimitiveParams)
        if (param == sdfParam) return name == "sdf";
    return false;
}

inline std::string number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string("(") + buf + ")";
}

/// The squared distance from centre c, as an expression.
inline std::string squaredDistance(const Vec3d& c) {
    return "((x-" + number(c.x) + ")^2+(y-" + number(c.y) + ")^2+(z-" + number(c.z) + ")^2)";
}

inline void requirePositive(const char* what, double v) {
    if (!(v > 0) || !std::isfinite(v))
        throw std::invalid_argument(std::string(what) + ": must be positive and finite");
}
inline void requireFinite(const char* what, const Vec3d& v) {
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::invalid_argument(std::string(what) + ": must be finite");
}

/// The parts joined, in one allocation's worth of appends (the expressions are built in loops).
inline std::string concat(std::initializer_list<std::string_view> parts) {
    std::string s;
    for (std::string_view part : parts) s += part;
    return s;
}

/// The signed distance to p relative to c, as the expressions x - c.x, y - c.y, z - c.z.
struct Offset {
    std::string x, y, z;
    explicit Offset(const Vec3d& c)
        : x("(x-" + number(c.x) + ")"),
          y("(y-" + number(c.y) + ")"),
          z("(z-" + number(c.z) + ")") {}
};

/// The "sdf" built-in: the smooth union of exact distance functions -- spheres, boxes
/// (rounded by box_rounding), capsules and tori about y -- so a distance bound of 1 holds.
inline BuiltinFunction sdfFunction(const BuiltinParams& p) {
    BuiltinFunction f;
    std::vector<std::string> operands;
    if (p.radii.size() != p.centers.size())
        throw std::invalid_argument("radii: one radius per centre");
    for (size_t i = 0; i < p.centers.size(); ++i) {
        requireFinite("centers", p.centers[i]);
        requirePositive("radii", p.radii[i]);
        operands.push_back(
            concat({"sqrt(", squaredDistance(p.centers[i]), ")-", number(p.radii[i])}));
    }

    if (p.boxHalfSizes.size() != p.boxCenters.size())
        throw std::invalid_argument("box_half_sizes: one per box centre");
    if (!(p.boxRounding >= 0) || !std::isfinite(p.boxRounding))
        throw std::invalid_argument("box_rounding: must be 0 or more, and finite");
    if (p.boxRounding > 0 && p.boxCenters.empty())
        throw std::invalid_argument("box_rounding: there are no boxes to round");
    for (size_t i = 0; i < p.boxCenters.size(); ++i) {
        requireFinite("box_centers", p.boxCenters[i]);
        const Vec3d& h = p.boxHalfSizes[i];
        for (int k = 0; k < 3; ++k) requirePositive("box_half_sizes", h[k]);
        if (!(p.boxRounding < std::min({h.x, h.y, h.z})))
            throw std::invalid_argument("box_rounding: must be below every box's half sizes");
        // Quilez's box: q = |p - c| - (h - r); the distance is |max(q, 0)| outside and max(q)
        // inside, less the rounding r. The exterior part is a square root of 0 over the whole
        // inside, whose derivative the tape takes as 0 (ops.h). On a face, where max(q) is 0,
        // min's tie gives its second operand: the interior part, whose gradient is the face's
        // normal (the first would give 0, the derivative of the constant).
        Offset o(p.boxCenters[i]);
        double r = p.boxRounding;
        std::string qx = concat({"(abs", o.x, "-", number(h.x - r), ")"}),
                    qy = concat({"(abs", o.y, "-", number(h.y - r), ")"}),
                    qz = concat({"(abs", o.z, "-", number(h.z - r), ")"});
        operands.push_back(concat({"sqrt(max(", qx, ",0)^2+max(", qy, ",0)^2+max(", qz,
                                   ",0)^2)+min(0,max(", qx, ",", qy, ",", qz, "))-", number(r)}));
    }

    if (p.capsuleEnds.size() != p.capsuleStarts.size())
        throw std::invalid_argument("capsule_ends: one per capsule start");
    if (p.capsuleRadii.size() != p.capsuleStarts.size())
        throw std::invalid_argument("capsule_radii: one per capsule start");
    if (!p.capsuleStarts.empty())
        // The distance from (px, py, pz) = p - a to the segment's point at fraction h of
        // b - a, h the closest point's, clamped to the segment. A function, so that the
        // offsets and h are compiled once.
        f.functions.push_back(
            "sdf_capsule(px, py, pz, bx, by, bz, h) = sqrt((px - bx*h)^2 + (py - by*h)^2 + "
            "(pz - bz*h)^2)");
    for (size_t i = 0; i < p.capsuleStarts.size(); ++i) {
        const Vec3d &a = p.capsuleStarts[i], &b = p.capsuleEnds[i];
        requireFinite("capsule_starts", a);
        requireFinite("capsule_ends", b);
        requirePositive("capsule_radii", p.capsuleRadii[i]);
        Vec3d ba = b - a;
        double len2 = glint::dot(ba, ba);
        Offset o(a);
        // A capsule whose ends coincide is a sphere: h is 0.
        std::string h =
            len2 > 0 ? concat({"min(max((", o.x, "*", number(ba.x), "+", o.y, "*", number(ba.y),
                               "+", o.z, "*", number(ba.z), ")/", number(len2), ",0),1)"})
                     : std::string("0");
        operands.push_back(
            concat({"sdf_capsule(", o.x, ",", o.y, ",", o.z, ",", number(ba.x), ",", number(ba.y),
                    ",", number(ba.z), ",", h, ")-", number(p.capsuleRadii[i])}));
    }

    if (p.torusMajorRadii.size() != p.torusCenters.size())
        throw std::invalid_argument("torus_major_radii: one per torus centre");
    if (p.torusMinorRadii.size() != p.torusCenters.size())
        throw std::invalid_argument("torus_minor_radii: one per torus centre");
    for (size_t i = 0; i < p.torusCenters.size(); ++i) {
        requireFinite("torus_centers", p.torusCenters[i]);
        requirePositive("torus_major_radii", p.torusMajorRadii[i]);
        requirePositive("torus_minor_radii", p.torusMinorRadii[i]);
        Offset o(p.torusCenters[i]);
        operands.push_back(
            concat({"sqrt((sqrt(", o.x, "^2+", o.z, "^2)-", number(p.torusMajorRadii[i]), ")^2+",
                    o.y, "^2)-", number(p.torusMinorRadii[i])}));
    }

    if (operands.empty())
        throw std::invalid_argument(
            "centers: sdf needs a primitive (centers and radii, box_centers, capsule_starts or "
            "torus_centers)");
    requirePositive("smoothness", p.smoothness);
    // Quilez's polynomial smooth minimum: min(a, b) - h^2 k / 4 with h = max(k - |a - b|, 0) /
    // k. Its gradient is a convex combination of the operands' (weights (k - |a-b|) / 2k and
    // the rest), so the union of distance functions keeps Lipschitz bound 1. smin is a
    // function, so that each operand is compiled once: written out inline, the accumulated
    // union would appear twice per level and the text double per primitive.
    std::string k = number(p.smoothness);
    f.functions.push_back("smin(a, b) = min(a, b) - (max(" + k + " - abs(a - b), 0) / " + k +
                          ")^2 * " + k + " / 4");
    std::string acc = operands[0];
    for (size_t i = 1; i < operands.size(); ++i)
        acc = concat({"smin(", acc, ", ", operands[i], ")"});
    f.expression = acc;
    f.lipschitz = 1;
    return f;
}

/// The expression of a built-in; throws std::invalid_argument for a bad parameter (the
/// message names it first, "name: why").
inline BuiltinFunction builtinFunction(const std::string& name, const BuiltinParams& p) {
    BuiltinFunction f;
    if (name == "sphere") {
        requirePositive("radius", p.radius);
        f.expression = "sqrt(x^2+y^2+z^2)-" + number(p.radius);
        f.lipschitz = 1;
    } else if (name == "torus") {
        requirePositive("major_radius", p.majorRadius);
        requirePositive("minor_radius", p.minorRadius);
        f.expression =
            "sqrt((sqrt(x^2+z^2)-" + number(p.majorRadius) + ")^2+y^2)-" + number(p.minorRadius);
        f.lipschitz = 1;
    } else if (name == "gyroid") {
        requirePositive("period", p.period);
        double k = 2 * kPiD / p.period;
        std::string X = "(" + number(k) + "*x)", Y = "(" + number(k) + "*y)",
                    Z = "(" + number(k) + "*z)";
        f.expression = "sin(" + X + ")*cos(" + Y + ")+sin(" + Y + ")*cos(" + Z + ")+sin(" + Z +
                       ")*cos(" + X + ")";
        // |df/dx| = k |cos kx cos ky - sin kx sin kz| <= k sqrt(cos^2 ky + sin^2 kz) by
        // Cauchy-Schwarz; the three squares sum to at most 3 k^2.
        f.lipschitz = std::sqrt(3.0) * k;
    } else if (name == "superellipsoid") {
        requirePositive("exponents", p.exponentE);
        requirePositive("exponents", p.exponentN);
        std::string e = number(2 / p.exponentE), n = number(2 / p.exponentN);
        f.expression = "(abs(x)^" + e + "+abs(y)^" + e + ")^" + number(p.exponentE / p.exponentN) +
                       "+abs(z)^" + n + "-1";
        // With a = 2/e and c = 2/n, f = N(x, y)^c + |z|^c - 1 for N = (|x|^a + |y|^a)^(1/a),
        // a norm when a >= 1: both terms are convex when, besides, c >= 1.
        f.convex = p.exponentE <= 2 && p.exponentN <= 2;
    } else if (name == "blob") {
        if (p.centers.empty()) throw std::invalid_argument("centers: a blob needs components");
        if (p.radii.size() != p.centers.size() || p.strengths.size() != p.centers.size())
            throw std::invalid_argument(
                "centers: centers, radii and strengths must have one entry per component");
        // POV-Ray's blob field: strength (1 - r^2 / R^2)^2 inside radius R, 0 outside.
        std::string sum;
        for (size_t i = 0; i < p.centers.size(); ++i) {
            requirePositive("radii", p.radii[i]);
            if (!std::isfinite(p.strengths[i]))
                throw std::invalid_argument("strengths: must be finite");
            sum += (i ? "+" : "") + number(p.strengths[i]) + "*max(0,1-" +
                   squaredDistance(p.centers[i]) + "/" + number(p.radii[i] * p.radii[i]) + ")^2";
        }
        f.expression = "-(" + sum + ")";
        f.solidAbove = true;
    } else if (name == "sdf") {
        f = sdfFunction(p);
    } else if (name == "heart") {
        // Taubin's heart surface, z up as usually drawn.
        f.expression = "(x^2+9/4*y^2+z^2-1)^3-x^2*z^3-9/80*y^2*z^3";
    } else if (name == "barth") {
        // Barth's sextic (65 nodes), w = 1, phi the golden ratio.
        std::string phi2 = number(std::pow((1 + std::sqrt(5.0)) / 2, 2));
        f.expression = "4*(" + phi2 + "*x^2-y^2)*(" + phi2 + "*y^2-z^2)*(" + phi2 +
                       "*z^2-x^2)-(1+2*" + number((1 + std::sqrt(5.0)) / 2) + ")*(x^2+y^2+z^2-1)^2";
    } else if (name == "noise") {
        // A sphere displaced outward by amplitude f_noise3d(frequency p): the surface lies
        // between radius and radius + amplitude (noise is in [0, 1]).
        requirePositive("radius", p.radius);
        requirePositive("frequency", p.frequency);
        if (!std::isfinite(p.amplitude)) throw std::invalid_argument("amplitude: must be finite");
        std::string k = number(p.frequency);
        f.expression = "sqrt(x^2+y^2+z^2)-" + number(p.radius) + "-" + number(p.amplitude) +
                       "*f_noise3d(" + k + "*x," + k + "*y," + k + "*z)";
        // |grad| <= 1 (the distance) + |amplitude| frequency |grad noise|, and |grad noise| <=
        // sqrt(3) times its bound along one axis (povray_noise.h). The bound is of the
        // Lipschitz part: noise also jumps by up to its evaluation error (some 1e-9), far
        // below any accuracy a tracer stops at.
        f.lipschitz = 1 + std::abs(p.amplitude) * p.frequency * std::sqrt(3.0) *
                              povray::noiseAxisSlopeBound(kNoiseGenerator);
    } else {
        throw std::invalid_argument("builtin: unknown function \"" + name + "\"");
    }
    return f;
}

}  // namespace glint::implicit
