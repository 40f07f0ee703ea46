// SPDX-License-Identifier: Apache-2.0
// The implicit shape plugin: hits, normals and error bounds against long-double references for
// every root finder, the container's caps and `open`, crossings stepped by tMin (as CSG and
// shadows walk them), max_trace, CSG with an implicit operand, renders with shadows in both
// integrators, parameter errors at file:line, and POV-Ray's max_gradient warning.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using Real = long double;
constexpr float kInf = std::numeric_limits<float>::infinity();
const char* const kMethods[] = {"interval", "bisection", "sphere",     "sphere_relaxed",
                                "segment",  "newton",    "polynomial", "auto"};

std::shared_ptr<glint::Shape> makeImplicit(const std::string& json) {
    return std::dynamic_pointer_cast<glint::Shape>(
        glint::test::createObject(glint::Kind::Shape, "implicit", json));
}

using glint::test::crossingsAlong;

// The hit's error box holds the exact surface point the ray meets, and the normal is the
// exact one to within float rounding.
void expectOnSphere(const glint::ShapeHit& h, const glint::Ray& ray, Real radius,
                    const std::string& what) {
    Real a = 0, b = 0, c = -radius * radius;
    for (int i = 0; i < 3; ++i) {
        a += Real(ray.d[i]) * ray.d[i];
        b += Real(ray.o[i]) * ray.d[i];
        c += Real(ray.o[i]) * ray.o[i];
    }
    Real t = (-b - std::sqrt(b * b - a * c)) / a;
    for (int i = 0; i < 3; ++i) {
        Real exact = Real(ray.o[i]) + t * ray.d[i];
        EXPECT_LE(std::abs(Real(h.p[i]) - exact), Real(h.pError[i])) << what << " axis " << i;
        EXPECT_NEAR(h.ng[i], double(exact / radius), 1e-5) << what;
    }
    // The bound is tight: a few float ulps of the point, not a tolerance.
    EXPECT_LT(glint::maxComponent(h.pError), 1e-5f) << what;
}

TEST(Implicit, SphereHitsForEveryMethod) {
    std::mt19937 rng(7);
    for (const char* m : kMethods) {
        for (const char* f : {R"("builtin": "sphere", "radius": 0.8)",
                              R"("expression": "x^2 + y^2 + z^2 - 0.64", "max_gradient": 4)"}) {
            // "polynomial" is only for polynomials (the built-in sphere is a distance).
            if (std::string(m) == "polynomial" && f[1] == 'b') continue;
            auto s = makeImplicit(std::string("{") + f + R"(, "method": ")" + m +
                                  R"(", "accuracy": 1e-4})");
            for (int i = 0; i < 200; ++i) {
                Vec3f target = glint::test::randomUnit(rng) * 0.7f;
                Vec3f o = glint::test::randomUnit(rng) * 3.f;
                glint::Ray ray{o, target - o};
                glint::ShapeHit h;
                ASSERT_TRUE(s->intersect(0, ray, 0, kInf, &h)) << m << " " << f;
                expectOnSphere(h, ray, 0.8L, std::string(m) + " " + f);
                EXPECT_TRUE(s->occluded(0, ray, 0, kInf));
                EXPECT_FALSE(s->occluded(0, ray, 0, h.t * 0.99f));
            }
        }
    }
}

// The ray's first crossing of an axis-aligned box [lo, hi], by slabs, in long double.
Real slabEntry(const glint::Ray& ray, const Vec3d& lo, const Vec3d& hi, int* axis) {
    Real tin = -std::numeric_limits<Real>::infinity();
    for (int i = 0; i < 3; ++i) {
        Real a = (Real(lo[i]) - ray.o[i]) / ray.d[i], b = (Real(hi[i]) - ray.o[i]) / ray.d[i];
        if (std::min(a, b) > tin) {
            tin = std::min(a, b);
            *axis = i;
        }
    }
    return tin;
}

TEST(Implicit, SdfBoxHitsAtTheSlabsForEveryMethod) {
    // A sharp box alone is exactly its slabs: the crossing, its error bound and the face's
    // normal, for oblique rays (whose direction, the fallback normal, is not the face's).
    const Vec3d lo{-0.4, -0.3, -0.2}, hi{0.6, 0.3, 0.4};
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    for (const char* m : kMethods) {
        if (std::string(m) == "polynomial") continue;  // not a polynomial
        auto s = makeImplicit(std::string(R"({"builtin": "sdf", "box_centers": [[0.1, 0, 0.1]],
            "box_half_sizes": [[0.5, 0.3, 0.3]], "method": ")") +
                              m + R"(", "accuracy": 1e-4})");
        for (int i = 0; i < 100; ++i) {
            Vec3f target{float(lo.x + (hi.x - lo.x) * u(rng)), float(lo.y + (hi.y - lo.y) * u(rng)),
                         float(lo.z + (hi.z - lo.z) * u(rng))};
            Vec3f o = glint::test::randomUnit(rng) * 3.f;
            glint::Ray ray{o, target - o};
            glint::ShapeHit h;
            ASSERT_TRUE(s->intersect(0, ray, 0, kInf, &h)) << m;
            int axis = 0;
            Real t = slabEntry(ray, lo, hi, &axis);
            for (int k = 0; k < 3; ++k) {
                Real exact = Real(ray.o[k]) + t * ray.d[k];
                EXPECT_LE(std::abs(Real(h.p[k]) - exact), Real(h.pError[k])) << m << " axis " << k;
                float n = k != axis ? 0.f : ray.d[axis] > 0 ? -1.f : 1.f;
                EXPECT_NEAR(h.ng[k], n, 1e-6) << m << " ray " << i;
            }
            EXPECT_LT(glint::maxComponent(h.pError), 1e-5f) << m;
        }
    }
}

TEST(Implicit, SdfCapsuleTorusAndRoundedBoxCrossingsAtKnownT) {
    struct Case {
        const char* what;
        std::string params;
        Vec3f o, d;
        std::vector<double> t;  // every crossing, exact
        Vec3f n;                // the first crossing's normal
    };
    const double r3 = std::sqrt(3.0);
    const Case cases[] = {
        // Capsule (-0.5, 0, 0)-(0.5, 0, 0), radius 0.2: the side, the end cap off-centre, and
        // along the axis through both caps.
        {"capsule side",
         R"("capsule_starts": [[-0.5, 0, 0]], "capsule_ends": [[0.5, 0, 0]],
          "capsule_radii": [0.2])",
         {0.2f, 3, 0},
         {0, -1, 0},
         {2.8, 3.2},
         {0, 1, 0}},
        {"capsule cap",
         R"("capsule_starts": [[-0.5, 0, 0]], "capsule_ends": [[0.5, 0, 0]],
          "capsule_radii": [0.2])",
         {0.6f, 3, 0},
         {0, -1, 0},
         {3 - std::sqrt(0.03), 3 + std::sqrt(0.03)},
         {0.5f, float(std::sqrt(0.03) / 0.2), 0}},
        {"capsule axis",
         R"("capsule_starts": [[-0.5, 0, 0]], "capsule_ends": [[0.5, 0, 0]],
          "capsule_radii": [0.2])",
         {3, 0, 0},
         {-1, 0, 0},
         {2.3, 3.7},
         {1, 0, 0}},
        // Torus about y, ring 0.6, tube 0.2: four crossings along x.
        {"torus",
         R"("torus_centers": [[0, 0, 0]], "torus_major_radii": [0.6],
          "torus_minor_radii": [0.2])",
         {3, 0, 0},
         {-1, 0, 0},
         {2.2, 2.6, 3.4, 3.8},
         {1, 0, 0}},
        // Cube of half size 0.5 rounded by 0.1: its corner along the diagonal lies at
        // 0.4 (1, 1, 1) + 0.1 (1, 1, 1) / sqrt 3.
        {"rounded box corner",
         R"("box_centers": [[0, 0, 0]], "box_half_sizes": [[0.5, 0.5, 0.5]],
          "box_rounding": 0.1)",
         {2, 2, 2},
         {-1, -1, -1},
         {2 - 0.4 - 0.1 / r3, 2 + 0.4 + 0.1 / r3},
         {float(1 / r3), float(1 / r3), float(1 / r3)}},
    };
    for (const char* m : kMethods) {
        if (std::string(m) == "polynomial") continue;
        for (const Case& c : cases) {
            auto s = makeImplicit(R"({"builtin": "sdf", )" + c.params + R"(, "method": ")" + m +
                                  R"(", "accuracy": 1e-4})");
            glint::Ray ray{c.o, c.d};
            std::vector<glint::ShapeHit> hits = crossingsAlong(*s, ray);
            ASSERT_EQ(hits.size(), c.t.size()) << m << " " << c.what;
            for (size_t i = 0; i < hits.size(); ++i)
                for (int k = 0; k < 3; ++k) {
                    Real exact = Real(c.o[k]) + Real(c.t[i]) * c.d[k];
                    EXPECT_LE(std::abs(Real(hits[i].p[k]) - exact), Real(hits[i].pError[k]))
                        << m << " " << c.what << " crossing " << i;
                }
            Vec3f n = glint::normalize(c.n);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(hits[0].ng[k], n[k], 1e-5) << m << " " << c.what;
        }
    }
}

// The superellipsoid with both exponents at most 2 is convex: the convex search ("auto" for it)
// finds every crossing interval subdivision finds, on rays through its box from all sides, for
// a round and a boxy one; with an exponent past 2 it is not convex and "convex" is refused.
TEST(Implicit, ConvexSearchAgreesWithIntervalsOnSuperellipsoids) {
    for (const char* exps : {"[1, 1]", "[0.3, 0.3]", "[1, 0.1]", "[2, 0.5]"}) {
        auto shape = [&](const char* method) {
            return makeImplicit(std::string(R"({"builtin": "superellipsoid", "exponents": )") +
                                exps + R"(, "method": ")" + method + R"("})");
        };
        auto convex = shape("convex"), automatic = shape("auto"), reference = shape("interval");
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(-1.f, 1.f);
        int crossings2 = 0;
        for (int i = 0; i < 300; ++i) {
            Vec3f o = glint::test::randomUnit(rng) * 4.f;
            Vec3f target{u(rng), u(rng), u(rng)};
            glint::Ray ray{o, target - o};
            std::vector<glint::ShapeHit> a = crossingsAlong(*convex, ray),
                                         r = crossingsAlong(*reference, ray);
            ASSERT_EQ(a.size(), r.size()) << exps << " ray " << i;
            ASSERT_EQ(crossingsAlong(*automatic, ray).size(), r.size()) << exps << " ray " << i;
            crossings2 += int(a.size());
            for (size_t k = 0; k < a.size(); ++k)
                for (int axis = 0; axis < 3; ++axis)
                    EXPECT_LE(std::abs(a[k].p[axis] - r[k].p[axis]),
                              a[k].pError[axis] + r[k].pError[axis])
                        << exps << " ray " << i << " crossing " << k;
        }
        EXPECT_GT(crossings2, 300) << exps;  // most rays cross twice
    }
    try {
        makeImplicit(R"({"builtin": "superellipsoid", "exponents": [3, 1], "method": "convex"})");
        ADD_FAILURE() << "a superellipsoid with e = 3 is not convex";
    } catch (const glint::Error& e) {
        EXPECT_NE(std::string(e.what()).find("\"convex\" needs f known to be convex"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Implicit, InsideFromTheSignOfF) {
    auto s = makeImplicit(R"({"builtin": "torus", "major_radius": 0.6, "minor_radius": 0.2})");
    EXPECT_TRUE(s->isSolid());
    EXPECT_TRUE(s->inside({0.6, 0, 0}));
    EXPECT_FALSE(s->inside({0, 0, 0}));
    EXPECT_FALSE(s->inside({0.81, 0, 0}));
    auto open = makeImplicit(R"({"expression": "x", "open": true})");
    EXPECT_FALSE(open->isSolid());
}

TEST(Implicit, CapsCloseTheSolidUnlessOpen) {
    // An infinite cylinder about z, cut by the container box at z = +-1.
    const char* cyl = R"("expression": "x^2 + y^2 - 0.25")";
    auto capped = makeImplicit(std::string("{") + cyl + "}");
    auto open = makeImplicit(std::string("{") + cyl + R"(, "open": true})");
    glint::Ray down{{0.1f, 0.1f, 3}, {0, 0, -1}};
    std::vector<glint::ShapeHit> hs = crossingsAlong(*capped, down);
    ASSERT_EQ(hs.size(), 2u);
    EXPECT_FLOAT_EQ(hs[0].t, 2);
    EXPECT_EQ(hs[0].ng.z, 1);
    EXPECT_FLOAT_EQ(hs[1].t, 4);
    EXPECT_EQ(hs[1].ng.z, -1);
    EXPECT_TRUE(crossingsAlong(*open, down).empty());
    // Across the cylinder: entering and leaving, normals out of the solid.
    glint::Ray across{{-3, 0.1f, 0.2f}, {1, 0, 0}};
    for (const auto* s : {capped.get(), open.get()}) {
        hs = crossingsAlong(*s, across);
        ASSERT_EQ(hs.size(), 2u);
        Real x = std::sqrt(0.25L - Real(0.1f) * Real(0.1f));
        EXPECT_LE(std::abs(Real(hs[0].p.x) + x), Real(hs[0].pError.x));
        EXPECT_LE(std::abs(Real(hs[1].p.x) - x), Real(hs[1].pError.x));
        EXPECT_LT(hs[0].ng.x, 0);
        EXPECT_GT(hs[1].ng.x, 0);
    }
}

TEST(Implicit, MaxTraceLimitsTheCrossings) {
    // Two spheres along x: four crossings, or the first max_trace of them.
    std::string f = R"("expression": "min(sqrt((x+0.5)^2+y^2+z^2), sqrt((x-0.5)^2+y^2+z^2)) - 0.3",
                       "container_min": [-1, -1, -1], "container_max": [1, 1, 1])";
    glint::Ray ray{{-3, 0.05f, 0}, {1, 0, 0}};
    EXPECT_EQ(crossingsAlong(*makeImplicit("{" + f + "}"), ray).size(), 4u);
    EXPECT_EQ(crossingsAlong(*makeImplicit("{" + f + R"(, "max_trace": 1})"), ray).size(), 1u);
    EXPECT_EQ(crossingsAlong(*makeImplicit("{" + f + R"(, "max_trace": 3})"), ray).size(), 3u);
}

TEST(Implicit, BlobIsPovRaysField) {
    // One component of strength 1 and radius 1: the field (1 - r^2)^2 equals 0.25 at
    // r = sqrt(0.5).
    auto s = makeImplicit(
        R"({"builtin": "blob", "centers": [[0, 0, 0]], "radii": [1], "strengths": [1],
            "threshold": 0.25})");
    glint::ShapeHit h;
    ASSERT_TRUE(s->intersect(0, {{-3, 0, 0}, {1, 0, 0}}, 0, kInf, &h));
    EXPECT_NEAR(h.p.x, -std::sqrt(0.5), 1e-6);
    EXPECT_LE(std::abs(Real(h.p.x) + std::sqrt(0.5L)), Real(h.pError.x));
    EXPECT_TRUE(s->inside({0, 0, 0}));
    EXPECT_EQ(h.ng.x, -1);
}

TEST(Implicit, CsgOperandAndShadows) {
    // A box minus an implicit sphere: along x the ray enters the box, leaves into the
    // sphere's hole, re-enters past it and leaves the box.
    glint::SceneDescription scene = glint::test::loadScene(R"({
      "camera": {"type": "perspective"},
      "shapes": [{"type": "difference", "children": [
        {"type": "box", "min": [-1, -1, -1], "max": [1, 1, 1]},
        {"type": "implicit", "builtin": "sphere", "radius": 0.5}]}]})");
    const glint::Shape& csg = *scene.shapes[0].shape;
    std::vector<glint::ShapeHit> hs = crossingsAlong(csg, {{-3, 0.1f, 0}, {1, 0, 0}});
    ASSERT_EQ(hs.size(), 4u);
    double x = std::sqrt(0.25 - 0.01);
    EXPECT_FLOAT_EQ(hs[0].p.x, -1);
    EXPECT_NEAR(hs[1].p.x, -x, 1e-6);
    EXPECT_GT(hs[1].ng.x, 0);  // out of the difference: into the hole
    EXPECT_NEAR(hs[2].p.x, x, 1e-6);
    EXPECT_FLOAT_EQ(hs[3].p.x, 1);
}

std::string litScene(const std::string& integrator) {
    // A camera looking down at an implicit sphere on a floor, a point light straight above:
    // the floor under the sphere is in its shadow.
    return R"({"render": {"resolution": [33, 33], "spp": 4, "seed": 1},
      "camera": {"type": "orthographic", "position": [0, 5, 0.001], "look_at": [0, 0, 0],
                 "up": [0, 0, -1], "height": 4},
      "integrator": {"type": ")" +
           integrator + R"("},
      "materials": [{"name": "m", "type": "diffuse", "reflectance": [0.8, 0.8, 0.8]}],
      "lights": [{"type": "point", "position": [0, 3, 0]}],
      "shapes": [
        {"type": "implicit", "material": "m", "builtin": "sphere", "radius": 0.5,
         "transform": [{"translate": [0, 1, 0]}]},
        {"type": "implicit", "material": "m", "expression": "y", "container_min": [-4, -1, -4],
         "container_max": [4, 0, 4]}]})";
}

TEST(Implicit, RendersWithShadowsInBothIntegrators) {
    for (const char* integrator : {"whitted", "path"}) {
        glint::SceneDescription scene = glint::test::loadScene(litScene(integrator));
        glint::RenderResult r = glint::test::render(scene);
        // Image centre: the sphere's top; just off the sphere's silhouette (radius 0.5 of the
        // half-width 2, so 4 pixels from the centre) the floor in the shadow; near the corner
        // the lit floor.
        float top = glint::luminance(glint::test::pixel(r.image, 16, 16));
        float shadow = glint::luminance(glint::test::pixel(r.image, 16, 21));
        float lit = glint::luminance(glint::test::pixel(r.image, 16, 30));
        EXPECT_GT(top, 0.05f) << integrator;
        EXPECT_GT(lit, 0.01f) << integrator;
        EXPECT_LT(shadow, 0.2f * lit) << integrator;
        EXPECT_EQ(r.nonFiniteSamples, 0u);
    }
}

// ---- Errors and the warning through the command line -----------------------------------------

struct ImplicitCli : ::testing::Test {
    void SetUp() override { dir = glint::test::makeTempDir(); }
    void TearDown() override { std::filesystem::remove_all(dir); }
    glint::test::CommandResult run(const std::string& shape, const std::string& extra = "") {
        std::string text = R"({"render": {"resolution": [16, 16], "spp": 1},
  "camera": {"type": "perspective", "position": [0, 0, 4], "look_at": [0, 0, 0]},
  "lights": [{"type": "point", "position": [2, 3, 4]}],
  "shapes": [
    )" + shape + R"(
  ]
})";
        scene = dir + "/scene.json";
        glint::test::writeFile(scene, text);
        source = text;
        return glint::test::runGlint("render " + scene + " -o " + dir + "/out.png --quiet " +
                                     extra);
    }
    std::string at(const std::string& marker) const {
        size_t pos = source.find(marker);
        int line = 1, col = 1;
        for (size_t i = 0; i < pos; ++i) {
            if (source[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        return scene + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
    }
    std::string dir, scene, source;
};

TEST_F(ImplicitCli, BadExpressionsAndParametersAreErrorsAtTheirLine) {
    struct Bad {
        std::string shape, marker, message;
    };
    const Bad bad[] = {
        {R"j({"type": "implicit", "expression": "x + * y"})j", "\"x + * y\"",
         "parameter 'expression' of 'implicit': column 5: unexpected '*'"},
        {R"j({"type": "implicit", "expression": "sqrt(x, y)"})j", "\"sqrt(x, y)\"",
         "column 1: 'sqrt' takes 1 arguments, not 2"},
        {R"j({"type": "implicit", "expression": "f(x)", "functions": ["f(a) = a +"]})j", "[\"f(a)",
         "parameter 'functions' of 'implicit': entry 1, column 11"},
        {R"j({"type": "implicit", "builtin": "gyroid", "radius": 2})j", "2}",
         "parameter 'radius' of 'implicit': is not used by builtin \"gyroid\""},
        {R"j({"type": "implicit", "builtin": "sphere", "radius": -1})j", "-1",
         "parameter 'radius' of 'implicit': must be positive"},
        {R"j({"type": "implicit", "expression": "x", "method": "magic"})j", "\"magic\"",
         "parameter 'method' of 'implicit': must be \"auto\""},
        {R"j({"type": "implicit", "expression": "sin(x)", "method": "polynomial"})j",
         "\"polynomial\"", "\"polynomial\" needs f to be a polynomial"},
        {R"j({"type": "implicit", "expression": "x", "accuracy": 0})j", "0}",
         "parameter 'accuracy' of 'implicit': must be positive"},
        {R"j({"type": "implicit", "expression": "x", "container_min": [1, 0, 0]})j", "[1, 0, 0]",
         "container_max"},
        {R"j({"type": "implicit", "builtin": "blob", "centers": [[0, 0, 0]], "radii": [1], "strengths": [1]})j",
         "{\"type\": \"implicit\"",
         "parameter 'threshold' of 'implicit': must be positive for a blob"},
        {R"j({"type": "implicit"})j", "{\"type\": \"implicit\"", "give exactly one of"},
    };
    for (const Bad& b : bad) {
        glint::test::CommandResult r = run(b.shape);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_EQ(r.output.rfind(at(b.marker) + "error: ", 0), 0u)
            << "expected " << at(b.marker) << "\ngot " << r.output;
        EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
    }
}

TEST_F(ImplicitCli, MaxGradientWarningOnlyWhenExceeded) {
    // |grad f| = 2 |p| up to 2 sqrt(3) in the container: max_gradient 2 is too small, 4 holds.
    std::string shape = R"({"type": "implicit", "expression": "x^2 + y^2 + z^2 - 0.5",
                           "method": "bisection", "max_gradient": )";
    glint::test::CommandResult low = run(shape + "2}");
    EXPECT_EQ(low.status, 0) << low.output;
    EXPECT_NE(low.output.find(at("2}") + "warning: implicit: the maximum gradient found was"),
              std::string::npos)
        << low.output;
    glint::test::CommandResult high = run(shape + "4}");
    EXPECT_EQ(high.status, 0) << high.output;
    EXPECT_EQ(high.output.find("warning"), std::string::npos) << high.output;
}

}  // namespace

namespace {

TEST_F(ImplicitCli, ShippedSceneRendersBothIntegrators) {
    // scenes/implicit.json at a small size, through the command line as a user runs it, with
    // each integrator: no errors, no warnings, an image written.
    for (const char* integrator : {"whitted", "path"}) {
        std::string out = dir + "/implicit-" + integrator + ".exr";
        glint::test::CommandResult r = glint::test::runGlint(
            "render '" + std::string(GLINT_SOURCE_DIR) + "/scenes/implicit.json' -o " + out +
            " --resolution 96x60 --spp 1 --quiet --integrator " + integrator);
        EXPECT_EQ(r.status, 0) << r.output;
        EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
        EXPECT_TRUE(std::filesystem::exists(out));
    }
}

}  // namespace
