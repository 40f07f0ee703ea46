// SPDX-License-Identifier: Apache-2.0
// The box solid and the four CSG operations: analytic hits and normals against long-double
// references, crossings counted by stepping tMin, coincident faces that must not speckle,
// spawned rays that must not re-enter the surface they leave, and the parameter errors.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using glint::Vec3f;
using Real = long double;

constexpr float kInf = std::numeric_limits<float>::infinity();

std::string sceneWith(const std::string& shape) {
    return R"({"camera": {"type": "perspective"}, "shapes": [)" + shape + "]}";
}

std::shared_ptr<glint::Shape> loadShape(const std::string& shapeJson) {
    glint::SceneDescription scene = glint::test::loadScene(sceneWith(shapeJson));
    return std::shared_ptr<glint::Shape>(std::move(scene.shapes[0].shape));
}

std::shared_ptr<glint::Shape> makeBox(const std::string& json) {
    return std::dynamic_pointer_cast<glint::Shape>(
        glint::test::createObject(glint::Kind::Shape, "box", json));
}

using glint::test::crossingsAlong;

// Roots of |o + t d - c|^2 = r^2 in long double (t0 <= t1); false on a miss.
bool sphereRoots(const glint::Ray& ray, Vec3f c, Real r, Real* t0, Real* t1) {
    Real f[3] = {Real(ray.o.x) - c.x, Real(ray.o.y) - c.y, Real(ray.o.z) - c.z};
    Real d[3] = {ray.d.x, ray.d.y, ray.d.z};
    Real a = 0, b = 0, cc = -r * r;
    for (int i = 0; i < 3; ++i) a += d[i] * d[i], b += f[i] * d[i], cc += f[i] * f[i];
    Real disc = b * b - a * cc;
    if (disc < 0) return false;
    Real s = std::sqrt(disc);
    *t0 = (-b - s) / a;
    *t1 = (-b + s) / a;
    return true;
}

struct RefPoint {
    Real x, y, z;
};
RefPoint at(const glint::Ray& r, Real t) {
    return {r.o.x + t * r.d.x, r.o.y + t * r.d.y, r.o.z + t * r.d.z};
}
// |n - (p - c) * sign / r|_1: distance of a hit normal from the analytic sphere normal.
Real normalError(Vec3f n, RefPoint p, Vec3f c, Real r, Real sign) {
    return std::abs(n.x - sign * (p.x - c.x) / r) + std::abs(n.y - sign * (p.y - c.y) / r) +
           std::abs(n.z - sign * (p.z - c.z) / r);
}

// ---- Box -----------------------------------------------------------------------------------

TEST(Box, KnownHitsNormalsAndBothCrossings) {
    auto box = makeBox(R"({"min": [-1, -2, -3], "max": [1, 2, 3]})");
    auto hits = crossingsAlong(*box, {{5, 0.5f, 0.25f}, {-1, 0, 0}});
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0].t, 4.f);
    EXPECT_EQ(hits[0].ng, (Vec3f{1, 0, 0}));
    EXPECT_EQ(hits[0].p, (Vec3f{1, 0.5f, 0.25f}));
    EXPECT_EQ(hits[1].t, 6.f);
    EXPECT_EQ(hits[1].ng, (Vec3f{-1, 0, 0}));
    // From inside: only the leaving crossing, outward normal.
    hits = crossingsAlong(*box, {{0, 0, 0}, {0, 0, 2}});
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].t, 1.5f);
    EXPECT_EQ(hits[0].ng, (Vec3f{0, 0, 1}));
    EXPECT_EQ(hits[0].p.z, 3.f);
    // Misses: pointing away, passing beside.
    glint::ShapeHit h;
    EXPECT_FALSE(box->intersect(0, {{5, 0, 0}, {1, 0, 0}}, 0, kInf, &h));
    EXPECT_FALSE(box->intersect(0, {{5, 2.5f, 0}, {-1, 0, 0}}, 0, kInf, &h));
    // The interval is open on the float t.
    EXPECT_FALSE(box->intersect(0, {{5, 0, 0}, {-1, 0, 0}}, 0, 4.f, &h));
    ASSERT_TRUE(box->intersect(0, {{5, 0, 0}, {-1, 0, 0}}, 4.f, kInf, &h));
    EXPECT_EQ(h.t, 6.f);
}

TEST(Box, RaysInFacePlanesAndZeroDirectionComponents) {
    auto box = makeBox("{}");
    glint::ShapeHit h;
    // In the plane y = 1 (a face plane), with +0 and -0 components: it only touches the
    // boundary, so no crossing, and nothing is NaN.
    for (float zero : {0.f, -0.f}) {
        EXPECT_FALSE(box->intersect(0, {{5, 1, 0}, {-1, zero, zero}}, 0, kInf, &h));
        EXPECT_FALSE(box->intersect(0, {{5, -1, 0.3f}, {-1, zero, 0}}, 0, kInf, &h));
        // Inside the slabs it is parallel to: both crossings, finite and exact.
        auto hits = crossingsAlong(*box, {{5, 0.5f, -0.25f}, {-1, zero, zero}});
        ASSERT_EQ(hits.size(), 2u);
        EXPECT_EQ(hits[0].t, 4.f);
        EXPECT_EQ(hits[1].t, 6.f);
        EXPECT_EQ(hits[0].p, (Vec3f{1, 0.5f, -0.25f}));
        for (const auto& x : hits)
            for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(x.pError[i]));
    }
    // Along an edge line (x = 1, y = 1): boundary only.
    EXPECT_FALSE(box->intersect(0, {{1, 1, 5}, {0, 0, -1}}, 0, kInf, &h));
    // Through an edge exactly (it touches (1, 1, 0)) without entering.
    EXPECT_FALSE(box->intersect(0, {{2, 0, 0}, {-1, 1, 0}}, 0, kInf, &h));
    // A zero direction never hits.
    EXPECT_FALSE(box->intersect(0, {{0, 0, 0}, {0, 0, 0}}, 0, kInf, &h));
}

TEST(Box, RandomRaysMatchLongDoubleSlabs) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-1, 1);
    Vec3f lo{-0.7f, 2.1f, -30}, hi{1.3f, 2.6f, -10};
    char buf[200];
    std::snprintf(buf, sizeof buf, R"({"min": [%.9g, %.9g, %.9g], "max": [%.9g, %.9g, %.9g]})",
                  lo.x, lo.y, lo.z, hi.x, hi.y, hi.z);
    auto box = makeBox(buf);
    Vec3f c = (lo + hi) * 0.5f, ext = (hi - lo) * 0.5f;
    int hits = 0, checked = 0;
    for (int i = 0; i < 20000; ++i) {
        Vec3f o = c + glint::test::randomUnit(rng) * std::pow(10.f, 1.5f + 2.5f * std::abs(u(rng)));
        Vec3f target = c + Vec3f{u(rng), u(rng), u(rng)} * ext * 1.3f;
        glint::Ray ray{o, target - o};
        // Reference slabs in long double.
        Real tNear = -1e300L, tFar = 1e300L, second = -1e300L;
        int axis = -1;
        for (int a = 0; a < 3; ++a) {
            Real t0 = (Real(lo[a]) - o[a]) / ray.d[a], t1 = (Real(hi[a]) - o[a]) / ray.d[a];
            if (t0 > t1) std::swap(t0, t1);
            if (t0 > tNear) {
                second = tNear;
                tNear = t0;
                axis = a;
            } else if (t0 > second) {
                second = t0;
            }
            tFar = std::min(tFar, t1);
        }
        bool refHit = tNear < tFar && tNear > 0;
        // Skip rays within rounding of an edge, where either face is a right answer.
        if (std::abs(tNear - tFar) < 1e-5L * tNear || std::abs(tNear - second) < 1e-5L * tNear)
            continue;
        glint::ShapeHit h;
        bool got = box->intersect(0, ray, 0, kInf, &h);
        ++checked;
        ASSERT_EQ(got, refHit) << i;
        if (!got) continue;
        ++hits;
        EXPECT_LE(std::abs(h.t - tNear), 0x1p-23L * tNear);
        ASSERT_EQ(std::abs(h.ng[axis]), 1.f);
        // The face coordinate is the face's value exactly; the others within pError.
        EXPECT_EQ(h.p[axis], ray.d[axis] > 0 ? lo[axis] : hi[axis]);
        EXPECT_EQ(h.pError[axis], 0.f);
        for (int a = 0; a < 3; ++a) {
            if (a == axis) continue;
            Real ref = Real(o[a]) + tNear * ray.d[a];
            EXPECT_LE(std::abs(h.p[a] - ref), h.pError[a]) << "axis " << a;
            EXPECT_GE(h.uv.x, 0.f);
            EXPECT_LE(h.uv.x, 1.f);
        }
        glint::Bounds3f b = box->bounds(0);
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(h.p[a] - h.pError[a], b.lower[a]);
            EXPECT_LE(h.p[a] + h.pError[a], b.upper[a]);
        }
    }
    EXPECT_GT(hits, checked / 2);
}

// The face coordinate is exact (zero error along the normal), so spawned rays start on the
// plane itself in object space; through the Embree path, under transforms and far out, they
// must still never hit the face they leave. Convex: outwards nothing, inwards another face.
TEST(Box, SpawnedRaysNeverHitTheirOwnFace) {
    struct Case {
        const char* box;
        const char* transform;
        Vec3f centre;
        float size;
    } cases[] = {
        {R"("min": [-1, -1, -1], "max": [1, 1, 1])", "[]", {0, 0, 0}, 2},
        {R"("min": [999.9, -0.1, 0], "max": [1000.1, 0.1, 0.05])", "[]", {1000, 0, 0.025f}, 0.2f},
        {R"("min": [-1, -2, -0.5], "max": [1, 2, 0.5])",
         R"([{"scale": [2, 0.5, 1.5]}, {"matrix": [1, 0.3, 0, 0, 0, 1, 0.2, 0, 0.1, 0, 1, 0]},
             {"rotate": [30, 1, 1, 0]}, {"translate": [30, -10, 20]}])",
         {30, -10, 20},
         4},
    };
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-1, 1);
    int total = 0, falseHits = 0;
    for (const Case& c : cases) {
        glint::SceneDescription scene = glint::test::loadScene(sceneWith(
            std::string(R"({"type": "box", )") + c.box + R"(, "transform": )" + c.transform + "}"));
        glint::EmbreeScene accel(scene);
        glint::EmbreeFloatModeScope floatMode;
        int spawned = 0, bad = 0;
        while (spawned < 20000) {
            Vec3f o = c.centre + glint::test::randomUnit(rng) * (c.size * 4);
            Vec3f target = c.centre + Vec3f{u(rng), u(rng), u(rng)} * (c.size * 0.3f);
            glint::SurfaceHit hit;
            if (!accel.intersect({o, glint::normalize(target - o)}, kInf, &hit)) continue;
            for (int k = 0; k < 10; ++k) {
                Vec3f w = glint::test::randomUnit(rng);
                glint::SurfaceHit again;
                bool got = accel.intersect(hit.spawnRay(w), kInf, &again);
                ++spawned;
                if (glint::dot(w, hit.ng) > 0)
                    bad += got;
                else
                    bad += !got || glint::dot(again.ng, hit.ng) > 0.999f;
            }
        }
        EXPECT_EQ(bad, 0) << c.box << " " << c.transform;
        total += spawned;
        falseHits += bad;
    }
    EXPECT_EQ(falseHits, 0) << "of " << total;
}

TEST(Box, InsideIsStrict) {
    auto box = makeBox(R"({"min": [0, 0, 0], "max": [1, 2, 3]})");
    EXPECT_TRUE(box->isSolid());
    EXPECT_TRUE(box->inside({0.5f, 1, 1.5f}));
    EXPECT_TRUE(box->inside({1e-30f, 1e-30f, 1e-30f}));
    EXPECT_FALSE(box->inside({0, 1, 1}));  // on a face
    EXPECT_FALSE(box->inside({1, 2, 3}));  // a corner
    EXPECT_FALSE(box->inside({0.5f, 2.0000002f, 1}));
    EXPECT_FALSE(box->inside({-0.5f, 1, 1}));
}

TEST(Box, RejectsEmptyOrInvertedCorners) {
    for (const char* json :
         {R"({"min": [0, 0, 0], "max": [1, 0, 1]})", R"({"min": [0, 0, 0], "max": [1, 1, -1]})"}) {
        try {
            makeBox(json);
            FAIL() << "expected an error for " << json;
        } catch (const glint::Error& e) {
            EXPECT_NE(e.message().find("'max'"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(makeBox(R"({"method": "fast"})"), glint::Error);
}

// ---- CSG: analytic cases ---------------------------------------------------------------------

// A sphere of radius 2 minus one of radius 1 centred on its surface at x = 2, the subtracted
// one placed by its centre or by a child transform: a ray from +x enters the cavity outside
// the result, and its first hit is the cavity wall, whose normal faces into the cavity.
TEST(Csg, DifferenceCavityNormalPointsIntoTheCavity) {
    const char* subtracted[] = {
        R"({"type": "sphere", "center": [2, 0, 0], "radius": 1})",
        R"({"type": "sphere", "radius": 1, "transform": {"translate": [2, 0, 0]}})",
        R"({"type": "sphere", "radius": 0.5, "transform": [{"scale": 2}, {"translate": [2, 0, 0]}]})",
    };
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    const Vec3f cA{0, 0, 0}, cB{2, 0, 0};
    for (const char* b : subtracted) {
        auto csg = loadShape(
            std::string(
                R"({"type": "difference", "children": [{"type": "sphere", "radius": 2}, )") +
            b + "]}");
        for (int i = 0; i < 500; ++i) {
            Vec3f o{5, u(rng), u(rng)}, target{-5, u(rng), u(rng)};
            glint::Ray ray{o, glint::normalize(target - o)};
            auto hits = crossingsAlong(*csg, ray);
            ASSERT_EQ(hits.size(), 2u) << b;
            Real b0, b1, a0, a1;
            ASSERT_TRUE(sphereRoots(ray, cB, 1, &b0, &b1));
            ASSERT_TRUE(sphereRoots(ray, cA, 2, &a0, &a1));
            // The cavity wall is where the ray leaves the subtracted sphere.
            EXPECT_LE(std::abs(hits[0].t - b1), 1e-6L * b1);
            EXPECT_LE(normalError(hits[0].ng, at(ray, b1), cB, 1, -1), 1e-5L) << b;
            EXPECT_LT(glint::dot(hits[0].ng, ray.d), 0.f);
            EXPECT_LE(std::abs(hits[1].t - a1), 1e-6L * a1);
            EXPECT_LE(normalError(hits[1].ng, at(ray, a1), cA, 2, 1), 1e-5L);
        }
    }
}

TEST(Csg, IntersectionLensBothHitsAnalytic) {
    auto lens = loadShape(R"({"type": "intersection", "children": [
        {"type": "sphere", "center": [-0.5, 0, 0]}, {"type": "sphere", "center": [0.5, 0, 0]}]})");
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> u(-0.35f, 0.35f);
    const Vec3f cA{-0.5f, 0, 0}, cB{0.5f, 0, 0};
    for (int i = 0; i < 1000; ++i) {
        Vec3f o{-5, u(rng), u(rng)}, target{5, u(rng), u(rng)};
        glint::Ray ray{o, target - o};  // unnormalised on purpose
        auto hits = crossingsAlong(*lens, ray);
        ASSERT_EQ(hits.size(), 2u);
        Real a0, a1, b0, b1;
        ASSERT_TRUE(sphereRoots(ray, cA, 1, &a0, &a1));
        ASSERT_TRUE(sphereRoots(ray, cB, 1, &b0, &b1));
        // Enters where it enters the second sphere, leaves where it leaves the first.
        EXPECT_LE(std::abs(hits[0].t - b0), 1e-6L * b0);
        EXPECT_LE(normalError(hits[0].ng, at(ray, b0), cB, 1, 1), 1e-5L);
        EXPECT_LE(std::abs(hits[1].t - a1), 1e-6L * a1);
        EXPECT_LE(normalError(hits[1].ng, at(ray, a1), cA, 1, 1), 1e-5L);
    }
    // Outside the lens's waist (|y| > sqrt(3)/2) a ray crosses both spheres but never both at once.
    glint::ShapeHit h;
    EXPECT_FALSE(lens->intersect(0, {{-5, 0.9f, 0}, {1, 0, 0}}, 0, kInf, &h));
}

TEST(Csg, MergeHasNoInteriorSurfacesUnionKeepsThem) {
    const char* children =
        R"("children": [{"type": "sphere", "center": [-0.5, 0, 0]},
                        {"type": "sphere", "center": [0.5, 0, 0]}])";
    auto merge = loadShape(std::string(R"({"type": "merge", )") + children + "}");
    auto unite = loadShape(std::string(R"({"type": "union", )") + children + "}");
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> u(-0.6f, 0.6f);
    for (int i = 0; i < 1000; ++i) {
        Vec3f o{-5, u(rng), u(rng)}, target{5, u(rng), u(rng)};
        glint::Ray ray{o, glint::normalize(target - o)};
        Real a0, a1, b0, b1;
        if (!sphereRoots(ray, {-0.5f, 0, 0}, 1, &a0, &a1) ||
            !sphereRoots(ray, {0.5f, 0, 0}, 1, &b0, &b1) || !(b0 < a1))
            continue;  // the ray must cross the overlap
        auto m = crossingsAlong(*merge, ray);
        ASSERT_EQ(m.size(), 2u);
        EXPECT_LE(std::abs(m[0].t - a0), 1e-6L * a0);
        EXPECT_LE(std::abs(m[1].t - b1), 1e-6L * b1);
        auto un = crossingsAlong(*unite, ray);
        ASSERT_EQ(un.size(), 4u);
        Real ref[4] = {a0, b0, a1, b1};
        for (int k = 0; k < 4; ++k) EXPECT_LE(std::abs(un[k].t - ref[k]), 1e-6L * ref[k]);
    }
    EXPECT_TRUE(merge->isSolid());
    // A union keeps interior surfaces: as an operand of CSG it must be a merge.
    EXPECT_FALSE(unite->isSolid());
}

// merge(A, B) minus a slab through the middle: nested CSG, and a CSG child under a transform.
TEST(Csg, NestedDifferenceOfMerge) {
    auto csg = loadShape(R"({"type": "difference", "children": [
        {"type": "merge", "children": [{"type": "sphere", "center": [-0.5, 0, 0]},
                                       {"type": "sphere", "center": [0.5, 0, 0]}]},
        {"type": "box", "min": [-0.125, -1, -1], "max": [0.125, 1, 1], "transform": {"scale": [2, 2, 2]}}]})");
    auto hits = crossingsAlong(*csg, {{-5, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 4u);
    float xs[4] = {-1.5f, -0.25f, 0.25f, 1.5f}, nx[4] = {-1, 1, -1, 1};
    for (int k = 0; k < 4; ++k) {
        EXPECT_FLOAT_EQ(hits[k].t, xs[k] + 5) << k;
        EXPECT_FLOAT_EQ(hits[k].ng.x, nx[k]) << k;
        EXPECT_EQ(hits[k].ng.x, hits[k].ns.x);
    }
    // Cutting faces are exact planes: the box's face coordinate survives the exact scale by 2.
    EXPECT_EQ(hits[1].p.x, -0.25f);
    EXPECT_TRUE(csg->inside({-1, 0, 0}));
    EXPECT_FALSE(csg->inside({0, 0, 0}));
    // On the cut plane the box says "outside" (its boundary is), so the difference keeps it.
    EXPECT_TRUE(csg->inside({0.25f, 0, 0}));
    EXPECT_TRUE(csg->inside({1, 0.5f, 0}));
    EXPECT_FALSE(csg->inside({1.6f, 0, 0}));
    EXPECT_TRUE(csg->isSolid());
}

TEST(Csg, InsideOfEachOperation) {
    const char* kids = R"("children": [{"type": "sphere", "center": [-0.5, 0, 0]},
                                       {"type": "box", "min": [0, -0.5, -0.5], "max": [2, 0.5, 0.5]}])";
    auto make = [&](const char* op) {
        return loadShape(std::string(R"({"type": ")") + op + R"(", )" + kids + "}");
    };
    struct Point {
        Vec3f p;
        bool inSphere, inBox;
    } points[] = {
        {{-1, 0, 0}, true, false},    {{0.25f, 0, 0}, true, true}, {{1.5f, 0, 0}, false, true},
        {{0, 0.9f, 0}, false, false}, {{0, 0, 0}, true, false},  // on the box face x = 0
        {{3, 0, 0}, false, false},
    };
    auto u = make("union"), m = make("merge"), i = make("intersection"), d = make("difference");
    for (const Point& p : points) {
        EXPECT_EQ(u->inside(glint::Vec3d(p.p)), p.inSphere || p.inBox);
        EXPECT_EQ(m->inside(glint::Vec3d(p.p)), p.inSphere || p.inBox);
        EXPECT_EQ(i->inside(glint::Vec3d(p.p)), p.inSphere && p.inBox);
        EXPECT_EQ(d->inside(glint::Vec3d(p.p)), p.inSphere && !p.inBox);
    }
}

TEST(Csg, BoundsFollowTheOperation) {
    const char* kids = R"("children": [{"type": "sphere"},
        {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "transform": {"translate": [0.5, 0, 0]}}])";
    auto make = [&](const char* op) {
        return loadShape(std::string(R"({"type": ")") + op + R"(", )" + kids + "}");
    };
    auto near = [](float a, float b) { return std::abs(a - b) < 1e-5f; };
    glint::Bounds3f u = make("union")->bounds(0), i = make("intersection")->bounds(0),
                    d = make("difference")->bounds(0);
    EXPECT_TRUE(near(u.lower.x, -1) && near(u.upper.x, 1.5f) && near(u.lower.y, -1));
    EXPECT_TRUE(near(i.lower.x, 0.5f) && near(i.upper.x, 1) && near(i.lower.y, 0) &&
                near(i.upper.y, 1));
    EXPECT_TRUE(near(d.lower.x, -1) && near(d.upper.x, 1) && near(d.upper.y, 1));
    // Conservative: the exact extents are inside.
    EXPECT_LE(i.lower.x, 0.5f);
    EXPECT_GE(u.upper.x, 1.5f);
    for (const char* op : {"union", "merge", "intersection", "difference"})
        EXPECT_TRUE(make(op)->bounded()) << op;
}

// POV-Ray's polyhedra are intersections of planes, each unbounded alone: the intersection is
// bounded by the polytope they enclose, whose box holds every hit and its error box, and which is
// as tight as its vertices; planes that leave a direction open keep it unbounded.
TEST(Csg, IntersectionsOfPlanesAreBoundedByTheirPolytope) {
    // shapes2.inc's tetrahedron: plane {-y, 1} and three planes {-z, 1} tilted by 19.47 degrees
    // about x and turned by 0, -120 and 120 about y; and the same, turned and moved.
    auto plane = [](const std::string& normal, const std::string& transform) {
        return R"({"type": "plane", "normal": )" + normal + R"(, "offset": 1)" +
               (transform.empty() ? "" : R"(, "transform": )" + transform) + "}";
    };
    auto tilted = [&](int turn) {
        return plane("[0, 0, -1]", R"([{"rotate": [19.47, 1, 0, 0]}, {"rotate": [)" +
                                       std::to_string(turn) + R"(, 0, 1, 0]}])");
    };
    std::string faces =
        plane("[0, -1, 0]", "") + ", " + tilted(0) + ", " + tilted(-120) + ", " + tilted(120);
    for (const char* placement : {"", R"(, "transform": [{"rotate": [35, 1, 2, 3]},
                                        {"translate": [300, -20, 7]}])"}) {
        auto tet =
            loadShape(R"({"type": "intersection", "children": [)" + faces + "]" + placement + "}");
        ASSERT_TRUE(tet->bounded()) << placement;
        glint::Bounds3f b = tet->bounds(0);
        // In its own space the bottom face is y = -1 and the apex is at y = 3 (the faces lean
        // 19.47 degrees: the base's corners are 2 sqrt(2) from the axis).
        if (*placement == 0) {
            EXPECT_NEAR(b.lower.y, -1, 1e-5);
            EXPECT_NEAR(b.upper.y, 3, 1e-3);
            EXPECT_NEAR(b.upper.z, 2 * std::sqrt(2.0), 1e-3);
        }
        // Rays from all around: every hit point, with its error box, lies in the bounds.
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> u(-1, 1);
        glint::Vec3f centre = 0.5f * (b.lower + b.upper);
        int hits = 0;
        for (int i = 0; i < 2000; ++i) {
            glint::Vec3f dir = glint::normalize(glint::Vec3f{u(rng), u(rng), u(rng)});
            glint::Vec3f o = centre - dir * 20.f + glint::Vec3f{u(rng), u(rng), u(rng)} * 1.5f;
            for (const glint::ShapeHit& h : crossingsAlong(*tet, {o, dir})) {
                ++hits;
                for (int k = 0; k < 3; ++k) {
                    EXPECT_LE(b.lower[k], h.p[k] - h.pError[k]) << i;
                    EXPECT_GE(b.upper[k], h.p[k] + h.pError[k]) << i;
                }
            }
        }
        EXPECT_GT(hits, 1000);
    }
    // A cube of six planes is its box; five leave it open, and four parallel to one axis (a
    // square prism) enclose no bounded polytope.
    const char* six[] = {"[1, 0, 0]",  "[-1, 0, 0]", "[0, 1, 0]",
                         "[0, -1, 0]", "[0, 0, 1]",  "[0, 0, -1]"};
    auto csgOf = [&](int count) {
        std::string kids;
        for (int i = 0; i < count; ++i) kids += (i ? ", " : "") + plane(six[i], "");
        return loadShape(R"({"type": "intersection", "children": [)" + kids + "]}");
    };
    auto cube = csgOf(6);
    ASSERT_TRUE(cube->bounded());
    glint::Bounds3f c = cube->bounds(0);
    for (int k = 0; k < 3; ++k) {
        EXPECT_LE(c.lower[k], -1.f);
        EXPECT_GE(c.lower[k], -1.0001f);
        EXPECT_GE(c.upper[k], 1.f);
        EXPECT_LE(c.upper[k], 1.0001f);
    }
    EXPECT_FALSE(csgOf(5)->bounded());
    EXPECT_FALSE(csgOf(4)->bounded());
    // A bounded operand still bounds the rest: the cube's box meets the sphere's.
    auto capped = loadShape(R"({"type": "intersection", "children": [)" + plane(six[0], "") +
                            R"(, {"type": "sphere", "radius": 0.5}]})");
    EXPECT_TRUE(capped->bounded());
    EXPECT_NEAR(capped->bounds(0).upper.x, 0.5f, 1e-5);
}

// More children than the walk keeps on the stack.
TEST(Csg, ManyChildren) {
    std::string kids = R"({"type": "box", "min": [-10, -1, -1], "max": [10, 1, 1]})";
    for (int k = 0; k < 11; ++k)
        kids += R"(, {"type": "sphere", "radius": 0.5, "center": [)" + std::to_string(2 * k - 10) +
                ", 0, 0]}";
    auto csg = loadShape(R"({"type": "difference", "children": [)" + kids + "]}");
    // Along the axis: the box's end faces are inside the first and last spheres, so the ray
    // enters and leaves the result once between each pair of neighbouring spheres.
    auto hits = crossingsAlong(*csg, {{-20, 0, 0}, {1, 0, 0}});
    ASSERT_EQ(hits.size(), 20u);
    for (size_t k = 0; k < hits.size(); ++k) {
        float x = -20 + hits[k].t;
        size_t slab = k / 2;  // two crossings per slab
        float expect = -9.5f + float(slab) * 2 + float(k % 2);
        EXPECT_FLOAT_EQ(x, expect) << k;
        EXPECT_FLOAT_EQ(hits[k].ng.x, k % 2 ? 1.f : -1.f) << k;
    }
}

// ---- Coincident faces ----------------------------------------------------------------------

// [-1,1]^3 minus a notch [0,1] x [-0.5,0.5]^2 that shares the face x = 1. The notch is given
// plainly or as a scaled, rotated box whose x = 1 face comes out of rounding: the two children
// then disagree on t at x = 1 by an ulp or so.
const char* kNotches[] = {
    R"({"type": "box", "min": [0, -0.5, -0.5], "max": [1, 0.5, 0.5]})",
    R"({"type": "box", "min": [0, -1.5, -1.5], "max": [3, 1.5, 1.5],
        "transform": [{"rotate_x": 90}, {"scale": 0.33333333333333333}]})",
    R"({"type": "box", "min": [-0.7, -0.5, -0.5], "max": [0.3, 0.5, 0.5],
        "transform": {"translate": [0.7, 0, 0]}})",
    // Far from the origin in its own space: the ray's origin rounds there by up to 5e-4, far
    // more than t's own rounding, and only the origin's error bound projected on the ray
    // covers it.
    R"({"type": "box", "min": [10000, -0.5, -0.5], "max": [10001, 0.5, 0.5],
        "transform": {"translate": [-10000, 0, 0]}})",
};

std::string notched(const char* notch, const char* method = "robust") {
    return std::string(R"({"type": "difference", "method": ")") + method +
           R"(", "children": [{"type": "box"}, )" + notch + "]}";
}

TEST(Csg, CoincidentFacesNeverSpeckle) {
    for (const char* notch : kNotches) {
        int failures[2] = {0, 0}, rays = 0;
        for (int naive = 0; naive < 2; ++naive) {
            auto csg = loadShape(notched(notch, naive ? "naive" : "robust"));
            std::mt19937 rng(21);
            std::uniform_real_distribution<float> u(-0.49f, 0.49f);
            std::uniform_real_distribution<float> start(1.2f, 5);
            for (int i = 0; i < 4000; ++i) {
                Vec3f o{start(rng), u(rng), u(rng)}, target{0, u(rng), u(rng)};
                // Every fourth ray straight down the axis: zero direction components.
                if (i % 4 == 0) target.y = o.y, target.z = o.z;
                glint::Ray ray{o, i % 2 ? target - o : glint::normalize(target - o)};
                glint::ShapeHit h;
                // On the notch bottom (within its error bound), facing the ray, at t = 1 for the
                // unnormalised rays: within 1e-3, which the far notch's origin rounding needs
                // and which a hit on x = 1 (t < 0.8) is far from.
                bool ok = csg->intersect(0, ray, 0, kInf, &h) && std::abs(h.p.x) <= 1e-6f &&
                          h.ng.x > 0.999f && std::abs(h.p.x) <= h.pError.x + 1e-30f &&
                          (i % 2 == 0 || std::abs(h.t - 1) < 1e-3f);
                if (!ok) ++failures[naive];
                rays += naive == 0;
            }
        }
        EXPECT_EQ(failures[0], 0) << "of " << rays << " rays, notch " << notch;
        std::printf(
            "[   INFO   ] coincident faces, notch %.40s...: robust %d, naive %d of %d rays "
            "speckle\n",
            notch, failures[0], failures[1], rays);
    }
}

// Stepping tMin from hit to hit (transmissive shadows, nested CSG) through coincident faces
// that change the result: the intersection of the cube and the notch box enters once at the
// shared face x = 1 although the two children report it at t an ulp apart, and the difference
// is entered once at the notch bottom.
TEST(Csg, CoincidentFacesCountOnceWhenStepping) {
    for (const char* notch : kNotches) {
        auto inter =
            loadShape(std::string(R"({"type": "intersection", "children": [{"type": "box"}, )") +
                      notch + "]}");
        auto diff = loadShape(notched(notch));
        std::mt19937 rng(23);
        std::uniform_real_distribution<float> u(-0.49f, 0.49f);
        int wrong = 0;
        for (int i = 0; i < 2000; ++i) {
            // Slightly tilted, staying clear of the notch's side walls down to x = 0.
            Vec3f o{5, 0.9f * u(rng), 0.9f * u(rng)};
            Vec3f target{-5, o.y + 0.05f * u(rng), o.z + 0.05f * u(rng)};
            glint::Ray ray{o, glint::normalize(target - o)};
            auto a = crossingsAlong(*inter, ray);
            bool ok = a.size() == 2 && std::abs(a[0].p.x - 1) < 1e-6f && a[0].ng.x > 0.999f &&
                      std::abs(a[1].p.x) < 1e-6f && a[1].ng.x < -0.999f;
            auto b = crossingsAlong(*diff, ray);
            ok = ok && b.size() == 2 && std::abs(b[0].p.x) < 1e-6f && b[0].ng.x > 0.999f &&
                 std::abs(b[1].p.x + 1) < 1e-6f;
            wrong += !ok;
        }
        EXPECT_EQ(wrong, 0) << notch;
    }
}

// Two boxes sharing the face x = 0, the second placed by a rotation, scale and translation: the
// merge has no surface there, so a ray through both crosses twice.
TEST(Csg, MergeOfBoxesSharingAFaceHasNoInteriorFace) {
    for (const char* second : {R"({"type": "box", "min": [0, -1, -1], "max": [1, 1, 1]})",
                               R"({"type": "box", "min": [-1.5, -3, -3], "max": [1.5, 3, 3],
              "transform": [{"rotate_x": 90}, {"scale": 0.33333333333333333}, {"translate": [0.5, 0, 0]}]})"}) {
        auto merge = loadShape(
            std::string(
                R"({"type": "merge", "children": [{"type": "box", "min": [-1, -1, -1], "max": [0, 1, 1]}, )") +
            second + "]}");
        std::mt19937 rng(29);
        std::uniform_real_distribution<float> u(-0.9f, 0.9f);
        int wrong = 0;
        for (int i = 0; i < 2000; ++i) {
            Vec3f o{-5, u(rng), u(rng)}, target{5, u(rng), u(rng)};
            auto h = crossingsAlong(*merge, {o, target - o});
            wrong += !(h.size() == 2 && std::abs(h[0].p.x + 1) < 1e-6f &&
                       std::abs(h[1].p.x - 1) < 1e-6f);
        }
        EXPECT_EQ(wrong, 0) << second;
    }
}

// Outside the notch the shared face x = 1 is still there, and the notch walls are hit from inside
// the notch.
TEST(Csg, NotchFacesOutsideTheCoincidentRegion) {
    for (const char* notch : kNotches) {
        auto csg = loadShape(notched(notch));
        glint::ShapeHit h;
        ASSERT_TRUE(csg->intersect(0, {{5, 0.75f, 0}, {-1, 0, 0}}, 0, kInf, &h));
        EXPECT_EQ(h.p.x, 1.f);
        EXPECT_EQ(h.ng, (Vec3f{1, 0, 0}));
        // From inside the notch towards +y: the notch wall y = 0.5, facing the notch.
        ASSERT_TRUE(csg->intersect(0, {{0.5f, 0, 0.1f}, {0, 1, 0}}, 0, kInf, &h));
        EXPECT_NEAR(h.p.y, 0.5f, 1e-6f);
        EXPECT_NEAR(h.ng.y, -1.f, 1e-6f);
        EXPECT_NEAR(h.t, 0.5f, 1e-6f);
    }
}

// ---- Spawned rays through the Embree scene -----------------------------------------------------

struct SpawnResult {
    int primary = 0, spawned = 0, falseHits = 0;
};

// Primary rays from object-space `from()` to `to()` hit a subtracted surface; from each hit,
// rays in random directions must not hit that surface again. `isFalse(objectHit, cosine, t,
// got)` judges a spawned ray's outcome in the CSG's object space.
template <typename From, typename To, typename OnSurface, typename IsFalse>
SpawnResult spawnFrom(const std::string& shapeJson, int primaries, std::mt19937& rng, From from,
                      To to, OnSurface onSurface, IsFalse isFalse) {
    glint::SceneDescription scene = glint::test::loadScene(sceneWith(shapeJson));
    const glint::Transform xf = scene.shapes[0].placements[0].renderFromObject;
    const glint::Transform inv = xf.inverse();
    glint::EmbreeScene accel(scene);
    glint::EmbreeFloatModeScope floatMode;
    SpawnResult r;
    for (int i = 0; i < primaries; ++i) {
        Vec3f o = xf.point(from(rng)), target = xf.point(to(rng));
        glint::SurfaceHit hit;
        if (!accel.intersect({o, target - o}, kInf, &hit)) continue;
        Vec3f objP = inv.point(hit.p);
        if (!onSurface(objP)) continue;
        ++r.primary;
        Vec3f objN = glint::normalize(inv.normal(hit.ng));
        for (int k = 0; k < 10; ++k) {
            Vec3f w = glint::test::randomUnit(rng);
            glint::SurfaceHit again;
            bool got = accel.intersect(hit.spawnRay(w), kInf, &again);
            ++r.spawned;
            // Judge in object space: the direction and t mapped back (t is shared).
            Vec3f objW = inv.vector(w);
            float cosine = glint::dot(glint::normalize(objW), objN);
            if (isFalse(got ? inv.point(again.p) : Vec3f{}, cosine, got ? again.t : -1.f,
                        glint::length(objW), got))
                ++r.falseHits;
        }
    }
    return r;
}

const char* kShearScale =
    R"([{"scale": [2, 0.5, 1.5]}, {"matrix": [1, 0.3, 0, 0, 0, 1, 0.2, 0, 0.1, 0, 1, 0]},
        {"translate": [3, -1, 2]}])";

TEST(Csg, SpawnedRaysLeaveTheNotchBottom) {
    std::uniform_real_distribution<float> u(-0.45f, 0.45f);
    std::mt19937 rng(31);
    int total = 0, falseHits = 0;
    for (const char* notch : kNotches)
        for (const char* transform : {"[]", kShearScale}) {
            std::string json = notched(notch);
            json.insert(json.size() - 1, std::string(R"(, "transform": )") + transform);
            SpawnResult r = spawnFrom(
                json, 2000, rng,
                [&](std::mt19937& g) {
                    return Vec3f{5, u(g), u(g)};
                },
                [&](std::mt19937& g) {
                    return Vec3f{0, u(g), u(g)};
                },
                [](Vec3f p) { return std::abs(p.x) < 1e-5f; },
                [](Vec3f p, float cosine, float, float, bool got) {
                    // Back on the notch bottom is always false; into the solid it must hit.
                    bool onBottom = got && std::abs(p.x) < 1e-5f && std::abs(p.y) < 0.499f &&
                                    std::abs(p.z) < 0.499f;
                    return onBottom || (cosine < 0 && !got);
                });
            EXPECT_GE(r.primary, 1900) << notch << " " << transform;
            EXPECT_EQ(r.falseHits, 0) << notch << " " << transform;
            total += r.spawned;
            falseHits += r.falseHits;
        }
    EXPECT_EQ(falseHits, 0) << "of " << total;
}

TEST(Csg, SpawnedRaysLeaveASphericalCavityWall) {
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    std::mt19937 rng(37);
    const Vec3f cB{2, 0, 0};
    auto onB = [&](Vec3f p) { return std::abs(glint::length(p - cB) - 1) < 1e-4f; };
    auto onA = [&](Vec3f p) { return std::abs(glint::length(p) - 2) < 1e-3f; };
    for (const char* transform : {"[]", kShearScale}) {
        std::string json = std::string(R"({"type": "difference", "transform": )") + transform +
                           R"(, "children": [{"type": "sphere", "radius": 2},
                               {"type": "sphere", "radius": 1, "transform": {"translate": [2, 0, 0]}}]})";
        SpawnResult r = spawnFrom(
            json, 3000, rng,
            [&](std::mt19937& g) {
                return Vec3f{5, u(g), u(g)};
            },
            [&](std::mt19937& g) {
                return Vec3f{0, u(g), u(g)};
            },
            onB,
            [&](Vec3f p, float cosine, float t, float wLength, bool got) {
                if (cosine < 0) return !got || (onB(p) && !onA(p));  // B is convex: never again
                // Into the cavity: B's far wall, a chord 2 cos away (in unit-length t).
                return got && onB(p) && t * wLength < cosine;
            });
        EXPECT_GE(r.primary, 2900) << transform;
        EXPECT_EQ(r.falseHits, 0) << "of " << r.spawned << ", transform " << transform;
    }
}

// The whole CSG under a non-uniform scale and a shear: hits land on the notch bottom in object
// space, at the expected t, with the normal mapped by the inverse transpose.
TEST(Csg, UnderNonUniformScaleAndShear) {
    for (const char* notch : kNotches) {
        std::string json = notched(notch);
        json.insert(json.size() - 1, std::string(R"(, "transform": )") + kShearScale);
        glint::SceneDescription scene = glint::test::loadScene(sceneWith(json));
        const glint::Transform xf = scene.shapes[0].placements[0].renderFromObject;
        glint::EmbreeScene accel(scene);
        glint::EmbreeFloatModeScope floatMode;
        Vec3f n = glint::normalize(xf.normal(Vec3f{1, 0, 0}));
        std::mt19937 rng(41);
        std::uniform_real_distribution<float> u(-0.49f, 0.49f);
        int failures = 0;
        for (int i = 0; i < 2000; ++i) {
            Vec3f o = xf.point(Vec3f{5, u(rng), u(rng)});
            Vec3f target = xf.point(Vec3f{0, u(rng), u(rng)});
            glint::SurfaceHit h;
            bool ok = accel.intersect({o, target - o}, kInf, &h);
            Vec3f objP = xf.inverse().point(h.p);
            ok = ok && std::abs(objP.x) < 1e-5f && std::abs(h.t - 1) < 1e-4f &&
                 glint::length(h.ng - n) < 1e-5f;
            failures += !ok;
        }
        EXPECT_EQ(failures, 0) << notch;
    }
}

// ---- Bad input -------------------------------------------------------------------------------

void expectError(const std::string& shapeJson, const std::string& fragment) {
    try {
        loadShape(shapeJson);
        ADD_FAILURE() << "expected an error for " << shapeJson;
    } catch (const glint::Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(Csg, RejectsBadInput) {
    for (const char* op : {"union", "merge", "intersection", "difference"}) {
        expectError(std::string(R"({"type": ")") + op + R"(", "children": [{"type": "sphere"}]})",
                    "at least 2");
        expectError(std::string(R"({"type": ")") + op + R"(", "children": []})", "at least 2");
        expectError(std::string(R"({"type": ")") + op + R"("})", "children");
    }
    // Children take no material, name or instances: the CSG object's apply.
    expectError(R"({"type": "difference", "children": [{"type": "sphere", "material": "m"},
                                                      {"type": "box"}]})",
                "material");
    expectError(R"({"type": "merge", "children": [{"type": "sphere"},
                                                 {"type": "box", "name": "b"}]})",
                "name");
    // A triangle mesh is not an analytic solid.
    expectError(R"({"type": "intersection", "children": [{"type": "sphere"},
        {"type": "mesh", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2]}]})",
                "triangle mesh");
    expectError(R"({"type": "difference", "method": "fast", "children": [{"type": "sphere"},
                                                                        {"type": "box"}]})",
                "method");
    // An open surface bounds no volume: it can be grouped by union but not classified.
    for (const char* op : {"merge", "intersection", "difference"})
        expectError(std::string(R"({"type": ")") + op +
                        R"(", "children": [{"type": "sphere"}, {"type": "disk"}]})",
                    "'disk', line 1) is not a solid");
    glint::SceneDescription grouped = glint::test::loadScene(
        sceneWith(R"({"type": "union", "children": [{"type": "sphere"}, {"type": "disk"}]})"));
    EXPECT_FALSE(grouped.shapes[0].shape->isSolid());
    expectError(R"({"type": "difference", "children": [{"type": "union", "children": [
                     {"type": "sphere"}, {"type": "box"}]}, {"type": "sphere"}]})",
                "use merge");
    expectError(R"({"type": "merge", "children": [{"type": "sphere", "method": "embree"},
                                                 {"type": "box"}]})",
                "native spheres");
    // A child's own parameters are checked as usual.
    expectError(R"({"type": "union", "children": [{"type": "sphere", "radius": -1},
                                                 {"type": "box"}]})",
                "radius");
}

}  // namespace

namespace {

// A chain of nested differences ((A - B1) - B2) - ... and the same solid as one difference
// A - B1 - B2 - ...: every crossing along every ray must agree. The nested one resumes each
// level's walk when its parent steps tMin to the last crossing instead of restarting it (which
// is what keeps its cost linear in the depth); the flat one needs no resuming.
TEST(Csg, NestedChainAgreesWithTheFlatDifference) {
    const int depth = 12;
    std::string nested = R"({"type": "sphere", "radius": 1})", flat = nested;
    for (int i = 0; i < depth; ++i) {
        char b[160];
        std::snprintf(b, sizeof b,
                      R"({"type": "sphere", "center": [%.3f, %.3f, 0.9], "radius": 0.2})",
                      0.25 * ((i * 37) % 7 - 3), 0.3 * ((i * 11) % 5 - 2));
        nested = std::string(R"({"type": "difference", "children": [)")
                     .append(nested)
                     .append(", ")
                     .append(b)
                     .append("]}");
        flat += std::string(", ") + b;
    }
    flat = std::string(R"({"type": "difference", "children": [)") + flat + "]}";
    auto a = glint::test::loadScene(sceneWith(nested)), b = glint::test::loadScene(sceneWith(flat));
    const glint::Shape &sn = *a.shapes[0].shape, &sf = *b.shapes[0].shape;
    std::mt19937 rng(5);
    int crossings = 0;
    for (int i = 0; i < 2000; ++i) {
        Vec3f o = glint::test::randomUnit(rng) * 4.f;
        glint::Ray ray{o, glint::normalize(glint::test::randomUnit(rng) * 0.8f - o)};
        float tn = 0, tf = 0;
        for (int k = 0; k < 12; ++k) {
            glint::ShapeHit hn, hf;
            bool gn = sn.intersect(0, ray, tn, 1e30f, &hn),
                 gf = sf.intersect(0, ray, tf, 1e30f, &hf);
            ASSERT_EQ(gn, gf) << "ray " << i << " crossing " << k;
            if (!gn) break;
            ++crossings;
            EXPECT_EQ(hn.t, hf.t);
            EXPECT_EQ(hn.ng, hf.ng);
            tn = hn.t, tf = hf.t;
        }
    }
    EXPECT_GT(crossings, 1500);
}

}  // namespace

namespace {

// A thin spherical shell, sphere minus a concentric sphere, seen along rays tangent to the inner
// sphere: the near-tangent crossings of the inner sphere are uncertain along the ray by about
// the sag across their error box, not by the error box over |n . d| (which is unbounded), so
// they must not swallow the outer sphere's entry, 1e-4 to 1e-5 away.
TEST(Csg, ThinShellSeenTangentToItsInnerSphere) {
    for (double outer : {0.5001, 0.50001}) {
        char json[256];
        std::snprintf(
            json, sizeof json,
            R"({"type": "difference", "children": [{"type": "sphere", "radius": %.9g}, {"type": "sphere", "radius": 0.5}]})",
            outer);
        auto scene = glint::test::loadScene(sceneWith(json));
        const glint::Shape& shell = *scene.shapes[0].shape;
        std::mt19937 rng(3);
        int misses = 0;
        for (int i = 0; i < 20000; ++i) {
            Vec3f n = glint::test::randomUnit(rng), t1, t2;
            glint::coordinateSystem(n, &t1, &t2);
            Vec3f d = t1;
            glint::Ray ray{n * 0.5f - d * 3.f, d};
            // The outer sphere's entry, from the rounded ray, in double.
            glint::Vec3d o(ray.o), dd(ray.d);
            double b = glint::dot(o, dd) / glint::dot(dd, dd);
            glint::Vec3d perp = o - dd * b;
            double tEntry =
                -b - std::sqrt((outer * outer - glint::dot(perp, perp)) / glint::dot(dd, dd));
            glint::ShapeHit h;
            if (!shell.intersect(0, ray, 0, 1e30f, &h) || std::abs(h.t - tEntry) > 1e-5) ++misses;
        }
        EXPECT_EQ(misses, 0) << "shell thickness " << outer - 0.5;
    }
}

}  // namespace

// ---- Polytopes: the slab fast path ------------------------------------------------------------

// An intersection of half-spaces only is clipped in one pass over its faces (common/
// csg_polytope.h); the same faces with a far sphere among them take the general walk. The
// sphere, radius 50 about the polytope, changes no crossing near it, so both must report the
// same crossings bit for bit: through faces, along edges and at vertices (where the slabs must
// leave the answer to the walk), from outside, from inside and from the surface.
namespace {

void expectSlabsMatchTheWalk(const std::string& faces, const std::vector<Vec3f>& corners) {
    auto slabs = loadShape(R"({"type": "intersection", "children": [)" + faces + "]}");
    auto walk = loadShape(R"({"type": "intersection", "children": [)" + faces +
                          R"(, {"type": "sphere", "radius": 50}]})");
    ASSERT_TRUE(slabs->bounded());
    const glint::Bounds3f b = slabs->bounds(0);
    const Vec3f centre = 0.5f * (b.lower + b.upper);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    auto same = [](const glint::ShapeHit& a, const glint::ShapeHit& c) {
        return a.t == c.t && a.p == c.p && a.pError == c.pError && a.ng == c.ng && a.ns == c.ns &&
               a.uv.x == c.uv.x && a.uv.y == c.uv.y;
    };
    int crossings = 0;
    for (int i = 0; i < 6000; ++i) {
        Vec3f dir = glint::test::randomUnit(rng);
        Vec3f o;
        switch (i % 4) {
            case 0:  // from outside, through the polytope or past it
                o = centre - dir * 6.f + Vec3f{u(rng), u(rng), u(rng)} * 1.2f;
                break;
            case 1:  // from inside
                o = centre + Vec3f{u(rng), u(rng), u(rng)} * 0.5f;
                break;
            case 2: {  // at a corner, or along an edge between two
                const Vec3f& v = corners[size_t(i / 4) % corners.size()];
                const Vec3f& w = corners[size_t(i / 4 + 1) % corners.size()];
                Vec3f target = i % 8 == 2 ? v : 0.5f * (v + w);
                o = target - dir * 5.f;
                dir = target - o;
                break;
            }
            default: {  // from a point on the surface, as a spawned ray starts
                std::vector<glint::ShapeHit> first =
                    crossingsAlong(*walk, {centre - dir * 6.f, dir});
                if (first.empty()) continue;
                o = first[0].p;
                dir = glint::test::randomUnit(rng);
            }
        }
        const glint::Ray ray{o, dir};
        std::vector<glint::ShapeHit> a = crossingsAlong(*slabs, ray),
                                     c = crossingsAlong(*walk, ray);
        ASSERT_EQ(a.size(), c.size()) << "ray " << i;
        for (size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same(a[k], c[k])) << "ray " << i;
        crossings += int(a.size());
        // Shadow rays: a segment ending short of, at or past the crossings.
        for (float tMax : {0.5f, 3.f, 5.f, 6.f, 8.f, kInf})
            EXPECT_EQ(slabs->occluded(0, ray, 0, tMax), walk->occluded(0, ray, 0, tMax))
                << "ray " << i << " tMax " << tMax;
    }
    EXPECT_GT(crossings, 6000);
}

std::string turnedPlane(double tilt, double turn) {
    return R"({"type": "plane", "normal": [0, 0, -1], "offset": 1, "transform": [)"
           R"({"rotate": [)" +
           std::to_string(tilt) + R"(, 1, 0, 0]}, {"rotate": [)" + std::to_string(turn) +
           R"(, 0, 1, 0]}]})";
}

}  // namespace

TEST(Csg, PolytopeSlabsReportTheWalksCrossingsOnACube) {
    // Six turns of one plane: the cube |x|, |y|, |z| < 1 to rounding, whose corners and edges
    // are known.
    std::string faces;
    for (int turn : {0, 90, 180, 270}) faces += turnedPlane(0, turn) + ", ";
    faces += turnedPlane(90, 0) + ", " + turnedPlane(-90, 0);
    std::vector<Vec3f> corners;
    for (float x : {-1.f, 1.f})
        for (float y : {-1.f, 1.f})
            for (float z : {-1.f, 1.f}) corners.push_back({x, y, z});
    // Neighbours in turn (a Gray code), so that the midpoints are on edges.
    corners = {corners[0], corners[1], corners[3], corners[2],
               corners[6], corners[7], corners[5], corners[4]};
    expectSlabsMatchTheWalk(faces, corners);
}

TEST(Csg, PolytopeSlabsReportTheWalksCrossingsOnADodecahedron) {
    // shapes2.inc's dodecahedron: two rings of five planes {-z, 1} tilted by -+26.57 degrees
    // about x and turned about y, and y = +-1, under rotated placements: rounding everywhere.
    // The aimed rays go at points of its top and bottom faces (the cube has exact corners).
    std::string faces;
    for (int i = 0; i < 5; ++i)
        faces += turnedPlane(-26.56505117708, -72.0 * i) + ", " +
                 turnedPlane(26.56505117708, -36.0 - 72.0 * i) + ", ";
    faces += R"({"type": "plane", "normal": [0, 1, 0], "offset": 1}, )"
             R"({"type": "plane", "normal": [0, -1, 0], "offset": 1})";
    expectSlabsMatchTheWalk(faces, {{0, 1, 0}, {0, -1, 0}, {0.5f, 1, 0.2f}, {-0.3f, -1, 0.4f}});
}
