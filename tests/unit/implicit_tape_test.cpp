// SPDX-License-Identifier: Apache-2.0
// The implicit surface's compiled functions and root finders (plugins/shapes/implicit), without
// plugins or scenes: the parser's precedence and POV-Ray's function semantics, the tape's
// gradient against central differences and hand derivatives, interval enclosures against
// sampled values, each root finder's first crossing against long-double roots, POV-Ray's
// max_gradient warning, and f_noise3d: the pattern texture's noise, its gradient against
// central differences, its slope bound and enclosures against sampled values.
#include "implicit/builtins.h"
#include "implicit/parser.h"
#include "implicit/root_finders.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace im = glint::implicit;
using glint::Vec3d;
using Real = long double;

im::Tape compile(const std::string& expr, const std::vector<std::string>& functions = {}) {
    im::TapeBuilder b;
    im::ExpressionParser p(b);
    for (const std::string& f : functions) p.declare(f);
    return b.finish(p.parse(expr));
}
double eval(const std::string& expr, double x = 0, double y = 0, double z = 0) {
    return im::evaluateTape<double>(compile(expr), x, y, z);
}
int errorColumn(const std::string& expr) {
    try {
        compile(expr);
    } catch (const im::ParseError& e) {
        return e.column;
    }
    return 0;
}

constexpr im::Method kAllMethods[] = {
    im::Method::Bisection, im::Method::Sphere, im::Method::SphereRelaxed, im::Method::Segment,
    im::Method::Interval,  im::Method::Newton, im::Method::Polynomial};

TEST(ImplicitParser, PrecedenceAndPovRaySemantics) {
    EXPECT_EQ(eval("-x^2", 3), -9);    // unary minus binds looser than ^
    EXPECT_EQ(eval("2^3^2"), 512);     // right-associative
    EXPECT_EQ(eval("x^-2", 2), 0.25);  // a signed exponent
    EXPECT_EQ(eval("1 + 2 * 3 - 4 / 2"), 5);
    EXPECT_EQ(eval("-x*-2", 3), 6);         // as POV-Ray 3.7 gives
    EXPECT_EQ(eval("(-2)^3"), -8);          // integer powers of negative bases are exact
    EXPECT_DOUBLE_EQ(eval("log(100)"), 2);  // POV-Ray's log is base 10 (measured)
    EXPECT_DOUBLE_EQ(eval("ln(exp(1.5))"), 1.5);
    EXPECT_EQ(eval("mod(-7, 3)"), -1);         // C's fmod, as POV-Ray (measured)
    EXPECT_EQ(eval("select(x, 1, 2)", 0), 2);  // a < 0 ? b : c (measured)
    EXPECT_EQ(eval("select(x, 1, 2)", -1), 1);
    EXPECT_EQ(eval("select(x, 1, 2, 3)", 0), 2);  // a = 0 picks the third (measured)
    EXPECT_EQ(eval("select(x, 1, 2, 3)", 1e-300), 3);
    EXPECT_EQ(eval("(x < 1) & y", 0, 2), 1);  // (measured: 1)
    EXPECT_EQ(eval("x < 1 | y", 5, 0), 0);
    EXPECT_EQ(eval("x <= 1", 1) + eval("x >= 2", 1) + eval("x != 1", 1) + eval("x = 1", 1), 2);
    EXPECT_EQ(eval("min(3, x, 2, 5)", 1), 1);
    EXPECT_EQ(eval("max(3, x, 2, 5)", 1), 5);
    EXPECT_DOUBLE_EQ(eval("atan2(1, 0)"), 0.5 * glint::kPiD);
    EXPECT_DOUBLE_EQ(eval("pow(x, 0.5)", 2), std::sqrt(2.0));
    EXPECT_EQ(eval("floor(-0.5)"), -1);
    // Outside their domains the functions take their domain edge's value, never NaN.
    EXPECT_EQ(eval("sqrt(x)", -4), 0);
    EXPECT_EQ(eval("asin(x)", 2), eval("asin(1)"));
    EXPECT_TRUE(std::isfinite(eval("ln(x)", -1)));
    EXPECT_EQ(eval("mod(x, 0)", 3), 0);
}

TEST(ImplicitParser, UserFunctionsExpandInline) {
    im::Tape t = compile("sq(x) + sq(y) + norm2(x, y, z)",
                         {"sq(a) = a*a", "norm2(a, b, c) = sq(a) + sq(b) + sq(c)"});
    EXPECT_DOUBLE_EQ(im::evaluateTape<double>(t, 1, 2, 3), 1 + 4 + 14);
    // Shared subexpressions: sq(x) and sq(y) are computed once.
    EXPECT_LE(t.size(), 10u);
    EXPECT_THROW(compile("f(x)", {"f(a) = g(a)"}), im::ParseError);  // g is declared after
    EXPECT_THROW(compile("sq(x, y)", {"sq(a) = a*a"}), im::ParseError);
}

TEST(ImplicitParser, ErrorsPointAtTheColumn) {
    EXPECT_EQ(errorColumn("x + * y"), 5);
    EXPECT_EQ(errorColumn("foo(x)"), 1);
    EXPECT_EQ(errorColumn("x + q"), 5);
    EXPECT_EQ(errorColumn("sqrt(x, y)"), 1);
    EXPECT_EQ(errorColumn("(x + y"), 7);
    EXPECT_EQ(errorColumn("x y"), 3);
    EXPECT_EQ(errorColumn("x # 2"), 3);
    EXPECT_EQ(errorColumn(""), 1);
    EXPECT_EQ(errorColumn("select(x, 1)"), 1);
    // Constant subexpressions that are undefined are refused when compiled.
    EXPECT_THROW(compile("x + 1/0"), std::domain_error);
}

// ---- Gradients --------------------------------------------------------------------------------

Vec3d gradient(const im::Tape& t, const Vec3d& p, double* value = nullptr) {
    using J = im::Jet<double, 3>;
    J x = J::constant(p.x), y = J::constant(p.y), z = J::constant(p.z);
    x.d[0] = y.d[1] = z.d[2] = 1;
    J v = im::evaluateTape<J>(t, x, y, z);
    if (value) *value = v.v;
    return {v.d[0], v.d[1], v.d[2]};
}

TEST(ImplicitTape, GradientMatchesHandDerivatives) {
    im::Tape t = compile("sin(x)*y^2 + exp(z)/x + atan2(y, x) + sqrt(x*x + z*z)");
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.2, 2);
    for (int i = 0; i < 200; ++i) {
        double x = u(rng), y = u(rng) - 1, z = u(rng) - 1;
        double r = std::sqrt(x * x + z * z);
        Vec3d hand{std::cos(x) * y * y - std::exp(z) / (x * x) - y / (x * x + y * y) + x / r,
                   2 * std::sin(x) * y + x / (x * x + y * y), std::exp(z) / x + z / r};
        double v;
        Vec3d g = gradient(t, {x, y, z}, &v);
        EXPECT_DOUBLE_EQ(v, im::evaluateTape<double>(t, x, y, z));
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(g[k], hand[k], 1e-13 * (1 + std::abs(hand[k])));
    }
}

TEST(ImplicitTape, GradientMatchesCentralDifferences) {
    // Every differentiable operation, away from its kinks.
    const char* exprs[] = {"x^3 - 2*x*y + z^-2",
                           "pow(x, 2.5) + pow(y, z)",
                           "sqrt(x) * ln(y) / log(z + 3)",
                           "sin(x)*cos(y)*tan(z/2)",
                           "asin(x/3) + acos(y/3)",
                           "atan2(z, x) * exp(-y)",
                           "abs(x - 5) + min(x, y) + max(y, z)",
                           "mod(x * 7, 1.3) + floor(0.1 * y)",
                           "select(x - 1.05, y, z) + select(y - 9, 1, 2, 3)",
                           "(x < 9) * y + (x > 9 | z > 9) * z"};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(1.1, 2.2);
    for (const char* e : exprs) {
        im::Tape t = compile(e);
        for (int i = 0; i < 100; ++i) {
            Vec3d p{u(rng), u(rng), u(rng)};
            Vec3d g = gradient(t, p);
            for (int k = 0; k < 3; ++k) {
                // A step where truncation (h^2 f''') and rounding (eps / h) errors balance.
                double h = 1e-5;
                Vec3d a = p, b = p;
                a[k] -= h;
                b[k] += h;
                double fd = (im::evaluateTape<double>(t, b.x, b.y, b.z) -
                             im::evaluateTape<double>(t, a.x, a.y, a.z)) /
                            (2 * h);
                // mod and floor jump: skip probes that straddle a jump.
                if (std::string(e).find("mod") != std::string::npos &&
                    std::floor(a.x * 7 / 1.3) != std::floor(b.x * 7 / 1.3))
                    continue;
                EXPECT_NEAR(g[k], fd, 1e-6 * (1 + std::abs(fd))) << e << " axis " << k;
            }
        }
    }
}

TEST(ImplicitTape, BuiltinsDifferentiateAndEncloseTheirFunctions) {
    im::BuiltinParams p;
    p.centers = {{-0.3, 0, 0}, {0.4, 0.1, 0.05}};
    p.radii = {0.6, 0.5};
    p.strengths = {1, 0.8};
    p.exponentE = 0.5;
    p.exponentN = 0.8;
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(-1, 1);
    im::EvalCounts counts;
    for (const char* name : im::kBuiltinNames) {
        im::BuiltinFunction bf = im::builtinFunction(name, p);
        im::Tape t = compile(bf.expression, bf.functions);
        for (int i = 0; i < 200; ++i) {
            Vec3d q{u(rng), u(rng), u(rng)};
            Vec3d g = gradient(t, q);
            // The declared Lipschitz bound holds.
            if (std::isfinite(bf.lipschitz)) {
                EXPECT_LE(glint::length(g), bf.lipschitz * (1 + 1e-12)) << name;
            }
            double fq = im::evaluateTape<double>(t, q.x, q.y, q.z);
            for (int k = 0; k < 3; ++k) {
                double h = 1e-6;
                Vec3d a = q, b = q;
                a[k] -= h;
                b[k] += h;
                double fa = im::evaluateTape<double>(t, a.x, a.y, a.z);
                double fb = im::evaluateTape<double>(t, b.x, b.y, b.z);
                double fd = (fb - fa) / (2 * h);
                // A probe across a kink (abs at 0 in the superellipsoid, max(0, .) at a blob's
                // rim, the smooth union's blend edge) has one-sided slopes that disagree.
                if (std::abs((fb - fq) - (fq - fa)) / h > 1e-2 * (1 + std::abs(fd))) continue;
                EXPECT_NEAR(g[k], fd, 1e-4 * (1 + std::abs(fd))) << name << " axis " << k;
            }
            Vec3d d{u(rng), u(rng), u(rng)};
            im::RayFunction rf(t, 0, q, d, &counts);
            im::Jet<im::Interval, 1> r = rf.range(0, 0.05);
            for (int k = 0; k <= 8; ++k) EXPECT_TRUE(r.v.contains(rf.value(0.05 * k / 8))) << name;
        }
    }
}

TEST(ImplicitTape, SmoothUnionGrowsLinearly) {
    // Forty spheres: each operand compiled once (written inline, the union's text would double
    // per sphere).
    im::BuiltinParams p;
    for (int i = 0; i < 40; ++i) {
        p.centers.push_back({1.0 * i, 0, 0});
        p.radii.push_back(0.1);
    }
    im::BuiltinFunction bf = im::builtinFunction("sdf", p);
    EXPECT_LT(bf.expression.size(), 40u * 120);
    im::Tape t = compile(bf.expression, bf.functions);
    EXPECT_LT(t.size(), 40u * 30);
    // Inside a sphere it is negative; on the axis beyond the first sphere, where the others'
    // distances exceed its own by more than the smoothness (no blend), it is the distance.
    EXPECT_LT(im::evaluateTape<double>(t, 39, 0.05, 0), 0);
    EXPECT_NEAR(im::evaluateTape<double>(t, -5, 0, 0), 5 - 0.1, 1e-12);
}

namespace sdf {

using Real = long double;
struct P3 {
    Real x, y, z;
};
Real norm(Real x, Real y, Real z) {
    return std::sqrt(x * x + y * y + z * z);
}
// Independent closed forms, in long double: the distance to a box by clamping, to a segment
// by projecting, to a torus by its ring.
Real boxDistance(P3 p, const glint::Vec3d& c, const glint::Vec3d& h, Real r) {
    Real q[3] = {std::abs(p.x - c.x) - (h.x - r), std::abs(p.y - c.y) - (h.y - r),
                 std::abs(p.z - c.z) - (h.z - r)};
    Real outside = norm(std::max(q[0], Real(0)), std::max(q[1], Real(0)), std::max(q[2], Real(0)));
    return outside + std::min(std::max({q[0], q[1], q[2]}), Real(0)) - r;
}
Real capsuleDistance(P3 p, const glint::Vec3d& a, const glint::Vec3d& b, Real r) {
    Real ba[3] = {Real(b.x) - a.x, Real(b.y) - a.y, Real(b.z) - a.z};
    Real pa[3] = {p.x - a.x, p.y - a.y, p.z - a.z};
    Real h = (pa[0] * ba[0] + pa[1] * ba[1] + pa[2] * ba[2]) /
             (ba[0] * ba[0] + ba[1] * ba[1] + ba[2] * ba[2]);
    h = std::clamp(h, Real(0), Real(1));
    return norm(pa[0] - h * ba[0], pa[1] - h * ba[1], pa[2] - h * ba[2]) - r;
}
Real torusDistance(P3 p, const glint::Vec3d& c, Real major, Real minor) {
    Real ring = std::sqrt((p.x - c.x) * (p.x - c.x) + (p.z - c.z) * (p.z - c.z)) - major;
    return std::sqrt(ring * ring + (p.y - c.y) * (p.y - c.y)) - minor;
}

}  // namespace sdf

TEST(ImplicitTape, SdfPrimitivesAreExactDistances) {
    // Each primitive alone (a one-operand union is the operand) against its closed form, at
    // points inside and out, and |grad f| = 1 wherever the distance is differentiable: inside
    // a sharp box too, where the exterior part is a square root of 0 (whose derivative taken
    // as 0.5 / 0 times 0 made the gradient NaN).
    struct Case {
        const char* what;
        im::BuiltinParams p;
        std::function<sdf::Real(sdf::P3)> exact;
    };
    std::vector<Case> cases;
    {
        im::BuiltinParams p;
        p.boxCenters = {{0.1, -0.2, 0.3}};
        p.boxHalfSizes = {{0.5, 0.3, 0.2}};
        cases.push_back({"box", p, [p](sdf::P3 q) {
                             return sdf::boxDistance(q, p.boxCenters[0], p.boxHalfSizes[0], 0);
                         }});
        p.boxRounding = 0.15;
        cases.push_back({"rounded box", p, [p](sdf::P3 q) {
                             return sdf::boxDistance(q, p.boxCenters[0], p.boxHalfSizes[0], 0.15);
                         }});
    }
    {
        im::BuiltinParams p;
        p.capsuleStarts = {{-0.4, 0.1, 0}};
        p.capsuleEnds = {{0.5, -0.2, 0.3}};
        p.capsuleRadii = {0.2};
        cases.push_back({"capsule", p, [p](sdf::P3 q) {
                             return sdf::capsuleDistance(q, p.capsuleStarts[0], p.capsuleEnds[0],
                                                         0.2);
                         }});
    }
    {
        im::BuiltinParams p;
        p.torusCenters = {{0, 0.1, -0.1}};
        p.torusMajorRadii = {0.6};
        p.torusMinorRadii = {0.2};
        cases.push_back({"torus", p, [p](sdf::P3 q) {
                             return sdf::torusDistance(q, p.torusCenters[0], 0.6, 0.2);
                         }});
    }
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    using J = im::Jet<double, 3>;
    for (const Case& c : cases) {
        im::BuiltinFunction bf = im::builtinFunction("sdf", c.p);
        EXPECT_EQ(bf.lipschitz, 1) << c.what;
        im::Tape t = compile(bf.expression, bf.functions);
        int inside = 0;
        for (int i = 0; i < 2000; ++i) {
            double x = u(rng), y = u(rng), z = u(rng);
            sdf::Real exact = c.exact({x, y, z});
            EXPECT_NEAR(im::evaluateTape<double>(t, x, y, z), double(exact), 1e-14)
                << c.what << " at " << x << " " << y << " " << z;
            inside += exact < 0;
            J jx = J::constant(x), jy = J::constant(y), jz = J::constant(z);
            jx.d[0] = jy.d[1] = jz.d[2] = 1;
            J v = im::evaluateTape<J>(t, jx, jy, jz);
            EXPECT_NEAR(std::sqrt(v.d[0] * v.d[0] + v.d[1] * v.d[1] + v.d[2] * v.d[2]), 1, 1e-12)
                << c.what << " at " << x << " " << y << " " << z;
        }
        EXPECT_GT(inside, 20) << c.what;  // the samples reach inside
    }
}

TEST(ImplicitTape, SdfParameterErrorsNameTheirParameter) {
    auto error = [](const im::BuiltinParams& p) {
        try {
            im::builtinFunction("sdf", p);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    im::BuiltinParams none;
    EXPECT_EQ(error(none).rfind("centers: sdf needs a primitive", 0), 0u) << error(none);
    im::BuiltinParams box;
    box.boxCenters = {{0, 0, 0}};
    box.boxHalfSizes = {{0.5, 0.2, 0.5}};
    box.boxRounding = 0.2;
    EXPECT_EQ(error(box).rfind("box_rounding: must be below", 0), 0u) << error(box);
    box.boxHalfSizes.clear();
    EXPECT_EQ(error(box).rfind("box_half_sizes: one per box", 0), 0u) << error(box);
    im::BuiltinParams capsule;
    capsule.capsuleStarts = {{0, 0, 0}};
    capsule.capsuleEnds = {{1, 0, 0}};
    EXPECT_EQ(error(capsule).rfind("capsule_radii: one per capsule start", 0), 0u)
        << error(capsule);
    capsule.capsuleEnds.clear();
    EXPECT_EQ(error(capsule).rfind("capsule_ends: one per capsule start", 0), 0u) << error(capsule);
    capsule.capsuleEnds = {{1, 0, 0}};
    capsule.capsuleRadii = {-1};
    EXPECT_EQ(error(capsule).rfind("capsule_radii: must be positive", 0), 0u) << error(capsule);
    im::BuiltinParams torus;
    torus.torusCenters = {{0, 0, 0}};
    torus.torusMajorRadii = {1};
    EXPECT_EQ(error(torus).rfind("torus_minor_radii: one per torus centre", 0), 0u) << error(torus);
    torus.torusMinorRadii = {0};
    EXPECT_EQ(error(torus).rfind("torus_minor_radii: must be positive", 0), 0u) << error(torus);
}

TEST(ImplicitTape, SdfSmoothUnionBlendsOnlyWithinTheSmoothness) {
    // A sphere and a box 1 apart: where their distances differ by more than the smoothness k
    // the union is the smaller; where they are equal it is that less k / 4.
    im::BuiltinParams p;
    p.centers = {{-1, 0, 0}};
    p.radii = {0.5};
    p.boxCenters = {{1, 0, 0}};
    p.boxHalfSizes = {{0.5, 0.5, 0.5}};
    p.smoothness = 0.2;
    im::BuiltinFunction bf = im::builtinFunction("sdf", p);
    im::Tape t = compile(bf.expression, bf.functions);
    EXPECT_NEAR(im::evaluateTape<double>(t, -1.2, 0, 0), -0.3, 1e-15);        // in the sphere
    EXPECT_NEAR(im::evaluateTape<double>(t, 1, 0.3, 0), -0.2, 1e-15);         // in the box
    EXPECT_NEAR(im::evaluateTape<double>(t, 0, 0, 0), 0.5 - 0.2 / 4, 1e-15);  // halfway
}

// ---- Interval enclosures ----------------------------------------------------------------------

TEST(ImplicitTape, EnclosuresContainSampledValuesAndSlopes) {
    const char* exprs[] = {"x^2 + y^2 + z^2 - 1",
                           "x^3 - 2*x*y + z^-2",
                           "sin(7*x)*cos(5*y) + tan(z)",
                           "sqrt(abs(x)) - 0.3",
                           "pow(abs(y), 0.7) + pow(abs(x) + 1, z)",
                           "exp(x) * ln(abs(y)) + log(abs(z) + 1)",
                           "asin(x) + acos(y/2) + atan2(y, x)",
                           "floor(3*x) + mod(5*y, 0.7) + select(z, x, y) + select(x, 1, 2, 3)",
                           "min(x, y, z) - max(x*y, z) + (x < y) + (y >= z & x != 0)",
                           "x / (y - 0.25)",
                           "sin(1000*x) + cos(x*y*z*100)"};
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    im::EvalCounts counts;
    for (const char* e : exprs) {
        im::Tape t = compile(e);
        for (int i = 0; i < 300; ++i) {
            Vec3d o{u(rng), u(rng), u(rng)}, d{u(rng), u(rng), u(rng)};
            im::RayFunction g(t, 0.1, o, d, &counts);
            double t0 = u(rng), t1 = t0 + std::pow(10.0, -4 * std::abs(u(rng)));
            im::Jet<im::Interval, 1> r = g.range(t0, t1);
            for (int k = 0; k <= 16; ++k) {
                double tk = t0 + (t1 - t0) * k / 16;
                double v = g.value(tk);
                // Values clamped to the double range are still enclosed by infinite bounds.
                EXPECT_TRUE(r.v.contains(v) || (v == DBL_MAX && r.v.hi == INFINITY) ||
                            (v == -DBL_MAX && r.v.lo == -INFINITY))
                    << e << " at t " << tk << ": " << v << " not in [" << r.v.lo << ", " << r.v.hi
                    << "]";
                double s = g.valueSlope(tk).second;
                if (!std::isfinite(s)) continue;
                EXPECT_TRUE(r.d[0].contains(s))
                    << e << " slope at t " << tk << ": " << s << " not in [" << r.d[0].lo << ", "
                    << r.d[0].hi << "]";
            }
        }
    }
    EXPECT_GT(counts.interval, 3000u);
}

TEST(ImplicitTape, EnclosuresAreRoundedOutward) {
    // 0.1 + 0.2 is not representable: the enclosure must straddle the exact sum.
    im::Interval s = im::Interval(0.1) + im::Interval(0.2);
    Real exact = Real(0.1) + Real(0.2);
    EXPECT_LT(Real(s.lo), exact);
    EXPECT_GT(Real(s.hi), exact);
    // The bound steps are std::nextafter's.
    for (double v : {0.0, -0.0, 1.0, -1.0, 0.1, -3e-310, DBL_MAX, -DBL_MAX, DBL_TRUE_MIN, 1e300}) {
        EXPECT_EQ(im::roundUp(v), std::nextafter(v, INFINITY)) << v;
        EXPECT_EQ(im::roundDown(v), std::nextafter(v, -INFINITY)) << v;
    }
    EXPECT_EQ(im::roundUp(INFINITY), INFINITY);
    EXPECT_EQ(im::roundDown(-INFINITY), -INFINITY);
    im::Interval q = im::Interval(1.0) / im::Interval(3.0);
    EXPECT_LT(Real(q.lo), 1.0L / 3);
    EXPECT_GT(Real(q.hi), 1.0L / 3);
    // Even powers of intervals holding 0 start at 0; sin reaches its crest.
    im::Interval sq = im::powIntOf(im::Interval(-1, 2), 2);
    EXPECT_EQ(sq.lo, 0);
    EXPECT_GE(sq.hi, 4);
    im::Interval sn = im::sinOf(im::Interval(1, 2));
    EXPECT_EQ(sn.hi, 1);
    EXPECT_LE(sn.lo, std::sin(1.0));
    EXPECT_EQ(im::tanOf(im::Interval(1.5, 1.6)).hi, INFINITY);
}

// ---- Root finders -----------------------------------------------------------------------------

struct Case {
    const char* name;
    std::string expr;
    double lipschitz;
    Vec3d o, d;
    Real root;  // first root along the ray, long double
};

// The first root of the unit sphere along o + t d, in long double from the float-exact ray.
Real sphereRoot(const Vec3d& o, const Vec3d& d, Real radius, bool second = false) {
    Real a = Real(d.x) * d.x + Real(d.y) * d.y + Real(d.z) * d.z;
    Real b = Real(o.x) * d.x + Real(o.y) * d.y + Real(o.z) * d.z;
    Real c = Real(o.x) * o.x + Real(o.y) * o.y + Real(o.z) * o.z - radius * radius;
    Real disc = std::sqrt(b * b - a * c);
    return second ? (-b + disc) / a : (-b - disc) / a;
}

TEST(ImplicitRoots, EveryMethodFindsTheFirstRoot) {
    std::vector<Case> cases;
    Vec3d o{-3, 0.31, 0.17}, d{1, 0.02, -0.01};
    cases.push_back({"sphere distance", "sqrt(x^2+y^2+z^2) - 1", 1, o, d, sphereRoot(o, d, 1)});
    cases.push_back({"sphere quadratic", "x^2+y^2+z^2 - 1", 30, o, d, sphereRoot(o, d, 1)});
    // From inside: the first crossing is the way out.
    Vec3d oi{0.1, -0.2, 0.05}, di{0.3, 0.9, -0.4};
    cases.push_back({"from inside", "x^2+y^2+z^2 - 1", 45, oi, di, sphereRoot(oi, di, 1, true)});
    // Two spheres on the ray: the nearer one's root, though the ray continues into the other.
    cases.push_back(
        {"nearer of two", "min(sqrt((x+1.5)^2+y^2+z^2) - 0.5, sqrt((x-1)^2+y^2+z^2) - 1)", 1,
         Vec3d{-4, 0.1, 0}, Vec3d{1, 0, 0}, sphereRoot(Vec3d{-2.5, 0.1, 0}, Vec3d{1, 0, 0}, 0.5)});
    // (The bounds hold on the whole search range t in [0, 10]: |grad f| grows along it.)
    // A cubic along x: x^3 - 2x - 5 = 0 at Wallis' root.
    Real wallis = 2.0945514815423265914823865405793029638573061056282391803041285290L;
    cases.push_back(
        {"Wallis cubic", "(x^3 - 2*x - 5) / 20", 15, Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, wallis});
    for (const Case& c : cases) {
        im::Tape t = compile(c.expr);
        for (im::Method m : kAllMethods) {
            im::EvalCounts counts;
            im::RayFunction g(t, 0, c.o, c.d, &counts);
            im::FinderSettings s;
            s.method = m;
            s.lipschitz = c.lipschitz;
            s.degree = im::polynomialDegree(t);  // -1 for the distance functions: intervals
            s.accuracy = 1e-3;
            s.step = 1e-2;
            im::Crossing x;
            ASSERT_TRUE(im::findCrossing(g, 0, 10, s, &x)) << c.name << " " << im::methodName(m);
            // The bracket holds the long-double root and is at the float resolution of t.
            EXPECT_LE(Real(x.lo), c.root) << c.name << " " << im::methodName(m);
            EXPECT_GE(Real(x.hi), c.root) << c.name << " " << im::methodName(m);
            EXPECT_LE(x.hi - x.lo, im::tResolution(0, 10)) << c.name << " " << im::methodName(m);
            EXPECT_GT(counts.total(), 0u);
        }
    }
}

TEST(ImplicitRoots, TorusAgainstLongDoubleRoots) {
    im::BuiltinParams p;
    p.majorRadius = 1;
    p.minorRadius = 0.3;
    im::Tape t = compile(im::builtinFunction("torus", p).expression);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1, 1);
    int hits = 0;
    for (int i = 0; i < 300; ++i) {
        // Rays in the plane y = y0 along x: (sqrt(x^2 + z0^2) - R)^2 + y0^2 = r^2 has
        // x = -sqrt((R + sqrt(r^2 - y0^2))^2 - z0^2) as its first root.
        double y0 = 0.29 * u(rng), z0 = 1.2 * u(rng);
        Real h = std::sqrt(0.09L - Real(y0) * y0);
        Real outer = (1 + h) * (1 + h) - Real(z0) * z0;
        if (outer <= 0) continue;
        Real root = 3 - std::sqrt(outer);  // o.x = -3
        for (im::Method m : kAllMethods) {
            im::EvalCounts counts;
            im::RayFunction g(t, 0, {-3, y0, z0}, {1, 0, 0}, &counts);
            im::FinderSettings s;
            s.method = m;
            s.lipschitz = 1;
            s.accuracy = 1e-4;
            s.step = 1e-3;
            im::Crossing x;
            ASSERT_TRUE(im::findCrossing(g, 0, 6, s, &x)) << im::methodName(m) << " ray " << i;
            EXPECT_LE(Real(x.lo), root + 1e-15L) << im::methodName(m);
            EXPECT_GE(Real(x.hi), root - 1e-15L) << im::methodName(m);
        }
        ++hits;
    }
    EXPECT_GT(hits, 100);
}

TEST(ImplicitRoots, PolynomialDegreeAndSeries) {
    EXPECT_EQ(im::polynomialDegree(compile("x^2 + y^2 + z^2 - 1")), 2);
    EXPECT_EQ(im::polynomialDegree(compile("(x*y - z)^3 / 4")), 6);
    EXPECT_EQ(im::polynomialDegree(compile("x / y")), -1);
    EXPECT_EQ(im::polynomialDegree(compile("sqrt(x)")), -1);
    EXPECT_EQ(im::polynomialDegree(compile("x^17")), -1);  // above the method's limit
    im::BuiltinParams bp;
    EXPECT_EQ(im::polynomialDegree(compile(im::builtinFunction("heart", bp).expression)), 6);
    EXPECT_EQ(im::polynomialDegree(compile(im::builtinFunction("barth", bp).expression)), 6);
    // The series along a ray is the polynomial in s: check it against the tape at a few s.
    im::Tape t = compile("(x^2 + 9/4*y^2 + z^2 - 1)^3 - x^2*z^3 - 9/80*y^2*z^3");
    Vec3d o{0.3, -0.2, 0.5}, d{0.7, 0.4, -0.6};
    im::Series ps = im::seriesAlongRay(t, o, d);
    EXPECT_EQ(ps.degree, 6);
    for (double sv : {-1.0, -0.3, 0.0, 0.4, 1.2}) {
        Vec3d p = o + d * sv;
        double direct = im::evaluateTape<double>(t, p.x, p.y, p.z);
        EXPECT_NEAR(im::hornerSeries(ps.c.data(), ps.degree, sv), direct,
                    1e-13 * (1 + std::abs(direct)));
    }
}

TEST(ImplicitRoots, PolynomialAgreesWithIntervalsOnSextics) {
    // The heart and Barth's sextic (65 nodes, roots pairing up): the polynomial method's first
    // crossing is the interval reference's on every ray.
    im::BuiltinParams bp;
    std::mt19937 rng(31);
    for (const char* name : {"heart", "barth"}) {
        im::Tape t = compile(im::builtinFunction(name, bp).expression);
        int degree = im::polynomialDegree(t), hits = 0;
        for (int i = 0; i < 500; ++i) {
            std::uniform_real_distribution<double> u(-1, 1);
            Vec3d o{3 * u(rng), 3 * u(rng), 3}, target{u(rng), u(rng), u(rng)};
            im::EvalCounts counts;
            im::RayFunction g(t, 0, o, target - o, &counts);
            im::FinderSettings s;
            s.degree = degree;
            im::Crossing ref, x;
            s.method = im::Method::Interval;
            bool hr = im::findCrossing(g, 0, 2, s, &ref);
            s.method = im::Method::Polynomial;
            bool hp = im::findCrossing(g, 0, 2, s, &x);
            ASSERT_EQ(hr, hp) << name << " ray " << i;
            if (!hr) continue;
            ++hits;
            EXPECT_NEAR(x.t, ref.t, (x.hi - x.lo) + (ref.hi - ref.lo) + 4 * im::tResolution(0, 2))
                << name << " ray " << i;
        }
        EXPECT_GT(hits, 100) << name;
    }
}

TEST(ImplicitRoots, MaxGradientWarningFiresExactlyWhenExceeded) {
    // f = 3x: every pair of evaluations sees gradient 3 along a ray down the x axis.
    im::Tape t = compile("3*x");
    for (double bound : {2.0, 3 * (1 - 1e-9), 3 * (1 + 1e-9), 4.0}) {
        for (im::Method m : {im::Method::Bisection, im::Method::Sphere}) {
            im::GradientMonitor monitor(bound);
            im::EvalCounts counts;
            im::RayFunction g(t, 0, {-2, 0, 0}, {1, 0, 0}, &counts);
            im::FinderSettings s;
            s.method = m;
            s.lipschitz = bound;
            s.monitor = &monitor;
            im::Crossing x;
            EXPECT_TRUE(im::findCrossing(g, 0, 4, s, &x));
            EXPECT_NEAR(monitor.seen(), 3, 1e-12);
            EXPECT_EQ(monitor.exceeded(), bound < 3) << bound;
            EXPECT_EQ(monitor.warning().empty(), bound >= 3);
        }
    }
    im::GradientMonitor m(2);
    m.observe(2);
    EXPECT_FALSE(m.exceeded());
    m.observe(std::nextafter(2.0, 3.0));
    EXPECT_TRUE(m.exceeded());
    EXPECT_NE(m.warning().find("max_gradient is 2"), std::string::npos);
}

TEST(ImplicitRoots, AnExactBoundRaisesNoWarningFromRounding) {
    // A distance function along its gradient (rays through the sphere's centre) has slope 1,
    // its bound, exactly; the quotients of its rounded values exceed 1 by an ulp on some steps,
    // which must not count as a gradient above the bound. A bound a little below 1 must.
    im::Tape t = compile("sqrt(x^2+y^2+z^2) - 0.5");
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (double bound : {1.0, 1 - 1e-9}) {
        for (im::Method m :
             {im::Method::Bisection, im::Method::Sphere, im::Method::SphereRelaxed}) {
            im::GradientMonitor monitor(bound);
            for (int i = 0; i < 200; ++i) {
                Vec3d d = glint::normalize(Vec3d{u(rng), u(rng), u(rng)});
                Vec3d o = d * -(2 + u(rng));
                im::EvalCounts counts;
                im::RayFunction g(t, 0, o, d, &counts);
                im::FinderSettings s;
                s.method = m;
                s.lipschitz = bound;
                s.monitor = &monitor;
                s.accuracy = 1e-4;
                im::Crossing x;
                EXPECT_TRUE(im::findCrossing(g, 0, 4, s, &x));
            }
            EXPECT_EQ(monitor.exceeded(), bound < 1) << im::methodName(m) << " " << bound;
        }
    }
}

TEST(ImplicitRoots, IntervalsFindAThinShellTheSamplersMiss) {
    // A shell 1e-4 thick at x = 0.5037, between samples: sampling every 1e-2 steps over it;
    // intervals do not.
    im::Tape t = compile("abs(x - 0.5037) - 0.5e-4");
    im::EvalCounts counts;
    im::RayFunction g(t, 0, {-1, 0.3, 0}, {1, 0, 0}, &counts);
    im::FinderSettings s;
    s.step = 1e-2;
    s.accuracy = 1e-2;
    s.lipschitz = 1;
    im::Crossing x;
    s.method = im::Method::Newton;
    EXPECT_FALSE(im::findCrossing(g, 0, 3, s, &x));
    s.method = im::Method::Interval;
    ASSERT_TRUE(im::findCrossing(g, 0, 3, s, &x));
    EXPECT_NEAR(x.t, 1.5037 - 0.5e-4, 1e-6);
}

// ---- f_noise3d ----------------------------------------------------------------------------------

TEST(ImplicitNoise, IsThePatternTexturesNoise) {
    // One implementation (plugins/common/noise): the tape's f_noise3d is POV-Ray's
    // Noise() with its default generator, bit for bit, and the gradient's value is the same.
    im::Tape t = compile("f_noise3d(x, y, z)");
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-40, 40);
    for (int i = 0; i < 500; ++i) {
        Vec3d p{u(rng), u(rng), u(rng)};
        double want = glint::povray::noise(p, 2);
        EXPECT_EQ(im::evaluateTape<double>(t, p.x, p.y, p.z), want);
        double v;
        gradient(t, p, &v);
        EXPECT_EQ(v, want);
    }
    // A function of its arguments, folded when they are constants.
    EXPECT_EQ(eval("f_noise3d(2*x, y + 1, -z)", 0.3, 0.4, 0.5),
              glint::povray::noise({0.6, 1.4, -0.5}, 2));
    EXPECT_EQ(compile("f_noise3d(0.1, 0.2, 0.3)").size(), 1u);
    EXPECT_NE(errorColumn("f_noise3d(x, y)"), 0);
}

TEST(ImplicitNoise, GradientMatchesCentralDifferences) {
    im::Tape t = compile("f_noise3d(x, y, z)");
    std::mt19937 rng(32);
    std::uniform_real_distribution<double> u(-6, 6);
    const double h = 1e-4;
    int compared = 0;
    for (int i = 0; i < 2000; ++i) {
        Vec3d p{u(rng), u(rng), u(rng)};
        Vec3d g = gradient(t, p);
        for (int k = 0; k < 3; ++k) {
            Vec3d a = p, b = p;
            a[k] -= h;
            b[k] += h;
            double fa = im::evaluateTape<double>(t, a.x, a.y, a.z);
            double fb = im::evaluateTape<double>(t, b.x, b.y, b.z);
            // Where the value clamps to 0 or 1 the slopes are one-sided.
            if (fa <= 0 || fa >= 1 || fb <= 0 || fb >= 1) continue;
            double fd = (fb - fa) / (2 * h);
            // The difference's truncation is h^2 / 6 times the third derivative, at most
            // 100 x 0.49 (the s-curve's third derivative is 12 and its second at most 6, times
            // the corner values of povray_noise.h's bound); its rounding, and a cell step it may
            // straddle, are within two evaluation errors over 2h.
            double bound = h * h / 6 * 100 * 0.49 + glint::povray::noiseEvaluationError(7, 2) / h;
            EXPECT_NEAR(g[k], fd, bound) << "at " << p.x << ", " << p.y << ", " << p.z;
            ++compared;
        }
    }
    EXPECT_GT(compared, 5000);
}

TEST(ImplicitNoise, SlopeBoundHoldsWhereTheGradientIsSampled) {
    // povray_noise.h derives |d noise / dx| <= 7 x 0.48985582 on every axis: the analytic
    // gradient at 200,000 points never exceeds it, and comes within a factor of 4 of it (a
    // bound far above every slope would make the tracers crawl).
    im::Tape t = compile("f_noise3d(x, y, z)");
    double bound = glint::povray::noiseAxisSlopeBound(2), seen = 0;
    EXPECT_DOUBLE_EQ(bound, 7 * 0.48985582);
    std::mt19937 rng(33);
    std::uniform_real_distribution<double> u(-50, 50);
    for (int i = 0; i < 200000; ++i) {
        Vec3d g = gradient(t, {u(rng), u(rng), u(rng)});
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(std::abs(g[k]), bound);
            seen = std::max(seen, std::abs(g[k]));
        }
    }
    EXPECT_GT(seen, bound / 4);
}

TEST(ImplicitNoise, EnclosuresContainSampledValuesAndSlopes) {
    // Segments from 1e-12 to 10 long, a third of them across a step of POV-Ray's cells below
    // zero (m - 1e-10, where the value steps from one cell's polynomial to the next's).
    im::Tape t = compile("f_noise3d(x, y, z)");
    std::mt19937 rng(34);
    std::uniform_real_distribution<double> u(-5, 5), unit(0, 1);
    std::uniform_int_distribution<int> lattice(-4, 0);
    im::EvalCounts counts;
    for (int i = 0; i < 3000; ++i) {
        Vec3d o{u(rng), u(rng), u(rng)}, d{u(rng), u(rng), u(rng)};
        double len = std::pow(10.0, -12 + 13 * unit(rng)) / glint::length(d);
        if (i % 3 == 0) o.x = double(lattice(rng)) - glint::povray::kPovEpsilon - 0.5 * len * d.x;
        im::RayFunction g(t, 0, o, d, &counts);
        im::Jet<im::Interval, 1> r = g.range(0, len);
        // The op's own enclosure is clipped to the noise's range (the ray function's level
        // subtraction then rounds it outward an ulp).
        im::Interval box[3];
        for (int k = 0; k < 3; ++k)
            box[k] = {std::min(o[k], o[k] + len * d[k]), std::max(o[k], o[k] + len * d[k])};
        im::Interval e = im::noise3dOf(box[0], box[1], box[2]);
        EXPECT_GE(e.lo, 0);
        EXPECT_LE(e.hi, 1);
        for (int k = 0; k <= 32; ++k) {
            double tk = len * k / 32;
            double v = g.value(tk);
            EXPECT_TRUE(r.v.contains(v)) << v << " not in [" << r.v.lo << ", " << r.v.hi << "]";
            double slope = g.valueSlope(tk).second;
            EXPECT_TRUE(r.d[0].contains(slope))
                << slope << " not in [" << r.d[0].lo << ", " << r.d[0].hi << "]";
        }
    }
    // The slope enclosure is the bound times the direction's components.
    im::RayFunction g(t, 0, {0.2, 0.3, 0.4}, {0.1, -0.2, 0.05}, &counts);
    im::Jet<im::Interval, 1> r = g.range(0, 1);
    double bound = glint::povray::noiseAxisSlopeBound(2) * (0.1 + 0.2 + 0.05);
    EXPECT_NEAR(r.d[0].hi, bound, 1e-12 * bound);
}

TEST(ImplicitNoise, BuiltinIsADisplacedSphereWithItsBound) {
    im::BuiltinParams p;
    p.radius = 0.6;
    p.amplitude = 0.3;
    p.frequency = 5;
    im::BuiltinFunction bf = im::builtinFunction("noise", p);
    EXPECT_DOUBLE_EQ(bf.lipschitz,
                     1 + 0.3 * 5 * std::sqrt(3.0) * glint::povray::noiseAxisSlopeBound(2));
    im::Tape t = compile(bf.expression, bf.functions);
    Vec3d q{0.1, -0.4, 0.25};
    EXPECT_DOUBLE_EQ(im::evaluateTape<double>(t, q.x, q.y, q.z),
                     glint::length(q) - 0.6 - 0.3 * glint::povray::noise(q * 5.0, 2));
    // The surface lies between radius and radius + amplitude: a ray from outside towards the
    // centre first crosses it there, by every method that takes a non-polynomial f.
    std::mt19937 rng(35);
    std::normal_distribution<double> n(0, 1);
    im::EvalCounts counts;
    for (int i = 0; i < 100; ++i) {
        Vec3d dir = glint::normalize(Vec3d{n(rng), n(rng), n(rng)});
        Vec3d o = dir * 2.0;
        im::RayFunction g(t, 0, o, -dir, &counts);
        im::FinderSettings s;
        s.lipschitz = bf.lipschitz;
        for (im::Method m : kAllMethods) {
            if (m == im::Method::Polynomial) continue;
            s.method = m;
            im::Crossing x;
            ASSERT_TRUE(im::findCrossing(g, 0, 2, s, &x)) << im::methodName(m);
            // The root is within its bracket, and the computed noise within its evaluation
            // error of the function whose surface lies in [0.6, 0.9].
            double slack = 0.3 * glint::povray::noiseEvaluationError(10, 2);
            EXPECT_GE(2 - x.lo, 0.6 - slack) << im::methodName(m);
            EXPECT_LE(2 - x.hi, 0.9 + slack) << im::methodName(m);
        }
    }
    EXPECT_THROW(im::builtinFunction("noise",
                                     [] {
                                         im::BuiltinParams b;
                                         b.frequency = 0;
                                         return b;
                                     }()),
                 std::invalid_argument);
}

}  // namespace
