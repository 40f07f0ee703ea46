// SPDX-License-Identifier: Apache-2.0
// The subdiv shape's feature-adaptive refinement and exact limit surface: adaptive dicing is
// crack-free and far smaller than uniform refinement at the same level while as close to the
// limit near the feature; patch bounds hold their patches; the "limit" method's hits lie on
// the limit surface and on the ray, and its silhouettes are Embree's at a high rate.
#include "test_support.h"

#include "subdiv/adaptive_mesh.h"
#include "subdiv/limit_intersector.h"
#include "subdiv/limit_surface.h"
#include "subdiv/osd_refiner.h"

#include "accel/embree_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using glint::SubdivisionCage;
using glint::Vec3d;
using glint::Vec3f;
namespace subdiv = glint::shapes::subdiv;

const glint::FileLoc kLoc{"test", 1, 1};

SubdivisionCage cubeCage() {
    SubdivisionCage cage;
    cage.positions = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                      {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    cage.indices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
    cage.faceSizes.assign(6, 4);
    return cage;
}

template <typename Direction>
uint32_t vertexOf(std::map<std::pair<int, std::pair<int, int>>, uint32_t>& index,
                  SubdivisionCage& cage, int k, int i, int j, Direction direction) {
    auto [it, fresh] = index.try_emplace({k, {i, j}}, uint32_t(cage.positions.size()));
    if (fresh) {
        Vec3d p = direction(k) * double(i) + direction(k + 1) * double(j);
        p.z = 0.3 * std::sin(1.5 * p.x) * std::cos(1.2 * p.y);
        cage.positions.push_back(Vec3f(p));
    }
    return it->second;
}

// Five sectors of kSide x kSide quads about the origin, their shared rays meeting there: one
// extraordinary vertex (valence 5), every other vertex regular (valence 4 inside, 3 on the
// boundary, 2 at the sectors' outer corners, which the boundary mode pins). The height
// z = 0.3 sin(1.5 x) cos(1.2 y) curves it.
constexpr int kSide = 4;
SubdivisionCage sectorCage() {
    SubdivisionCage cage;
    constexpr int kSectors = 5;
    constexpr double kRadius = 2;
    auto direction = [](int k) {
        const double a = 2 * std::numbers::pi * k / kSectors;
        return Vec3d{std::cos(a), std::sin(a), 0} * (kRadius / kSide);
    };
    // Vertex (i, j) of sector k: i along ray k, j along ray k + 1; i = 0 lies on ray k + 1
    // (sector k + 1's j = 0 row), so each ray's vertices are made once.
    std::map<std::pair<int, std::pair<int, int>>, uint32_t> index;
    auto vertex = [&](int k, int i, int j) -> uint32_t {
        if (i == 0 && j == 0) return 0;
        if (i == 0) return vertexOf(index, cage, (k + 1) % kSectors, j, 0, direction);
        return vertexOf(index, cage, k, i, j, direction);
    };
    cage.positions.push_back({0, 0, 0});
    for (int k = 0; k < kSectors; ++k)
        for (int j = 0; j < kSide; ++j)
            for (int i = 0; i < kSide; ++i)
                cage.indices.insert(cage.indices.end(),
                                    {vertex(k, i, j), vertex(k, i + 1, j), vertex(k, i + 1, j + 1),
                                     vertex(k, i, j + 1)});
    cage.faceSizes.assign(cage.indices.size() / 4, 4);
    return cage;
}

// Where a ray crosses a triangle (Moller-Trumbore in double), or -1.
double crossTriangle(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b,
                     const Vec3d& c) {
    const Vec3d e1 = b - a, e2 = c - a, pv = cross(d, e2);
    const double det = dot(e1, pv);
    if (det == 0) return -1;
    const Vec3d tv = o - a, qv = cross(tv, e1);
    const double b1 = dot(tv, pv) / det, b2 = dot(d, qv) / det;
    if (b1 < 0 || b2 < 0 || b1 + b2 > 1) return -1;
    return dot(e2, qv) / det;
}

// The nearest crossing of a mesh, brute force, or -1.
double meshHit(const glint::TriangleMesh& mesh, const Vec3d& o, const Vec3d& d) {
    double best = -1;
    for (size_t i = 0; i < mesh.indices.size(); i += 3) {
        const double t = crossTriangle(o, d, Vec3d(mesh.positions[mesh.indices[i]]),
                                       Vec3d(mesh.positions[mesh.indices[i + 1]]),
                                       Vec3d(mesh.positions[mesh.indices[i + 2]]));
        if (t > 0 && (best < 0 || t < best)) best = t;
    }
    return best;
}

// The nearest crossing of the limit surface over all patches, with the patch, or false.
bool limitHit(const subdiv::LimitIntersector& limit, const Vec3d& o, const Vec3d& d,
              glint::ShapeHit* hit, uint32_t* patch) {
    bool found = false;
    float tMax = 1e30f;
    const glint::Ray ray{Vec3f(o), Vec3f(d)};
    for (uint32_t i = 0; i < limit.primitiveCount(); ++i) {
        glint::ShapeHit h;
        if (limit.intersect(i, ray, 0, tMax, &h)) {
            *hit = h;
            *patch = i;
            tMax = h.t;
            found = true;
        }
    }
    return found;
}

// The largest |S_uu| + |S_uv| + |S_vv| over a patch, sampled densely: it bounds the second
// derivative along any unit direction in (u, v) there (as subdiv_test's rateBound).
double maxSecondDerivative(const subdiv::LimitSurface& s, size_t patch) {
    constexpr int n = 8;
    const subdiv::LimitSurface::Patch& p = s.patch(patch);
    double m = 0;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            auto e = s.evaluate(patch, p.u0 + p.size * i / n, p.v0 + p.size * j / n);
            m = std::max(m, length(e.duu) + length(e.duv) + length(e.dvv));
        }
    return m;
}

TEST(SubdivAdaptive, FarFewerTrianglesThanUniformAndAsCloseNearTheFeature) {
    const SubdivisionCage cage = sectorCage();
    constexpr int kLevel = 4;
    const glint::TriangleMesh uniform = subdiv::refineToLimit(cage, kLevel, kLoc);
    const subdiv::LimitSurface surface(cage, kLevel, kLoc);
    const glint::TriangleMesh adaptive = subdiv::tessellatePatches(surface, 1);
    std::printf("[subdiv] level %d: uniform %u triangles, adaptive %u (%.1f%%)\n", kLevel,
                uniform.triangleCount(), adaptive.triangleCount(),
                100.0 * adaptive.triangleCount() / uniform.triangleCount());
    EXPECT_LT(adaptive.triangleCount() * 8, uniform.triangleCount());

    // Rays straight down near the extraordinary vertex, where the patches are deepest: there
    // the adaptive mesh's cells are uniform level 4's, and must be within its bound M h^2
    // (subdiv_test's rateBound: M the cell's largest second derivative, h its side).
    const subdiv::LimitIntersector limit(std::make_unique<subdiv::LimitSurface>(cage, 10, kLoc));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> r(-0.12, 0.12);
    double worstAdaptive = 0, worstUniform = 0, worstAdaptiveOfBound = 0;
    int near = 0;
    for (int k = 0; k < 400; ++k) {
        const Vec3d o{r(rng), r(rng), 5}, d{0, 0, -1};
        glint::ShapeHit h;
        uint32_t patch = 0;
        ASSERT_TRUE(limitHit(limit, o, d, &h, &patch));
        // The cell of level kLevel the hit lies in, on the adaptive surface's deepest patches.
        bool deepest = false;
        size_t cell = 0;
        for (size_t i = 0; i < surface.patchCount(); ++i) {
            const subdiv::LimitSurface::Patch& p = surface.patch(i);
            if (p.ptexFace == limit.surface().patch(patch).ptexFace && p.depth == kLevel &&
                h.uv.x >= p.u0 && h.uv.x <= p.u0 + p.size && h.uv.y >= p.v0 &&
                h.uv.y <= p.v0 + p.size) {
                deepest = true;
                cell = i;
            }
        }
        if (!deepest) continue;
        ++near;
        const double h2 = surface.patch(cell).size * surface.patch(cell).size;
        const double bound = maxSecondDerivative(surface, cell) * h2;
        const Vec3d n(h.ng), p(h.p);
        // The meshes' float vertices add their rounding, a float ulp of the coordinates.
        const double rounding = 2 * glint::kMachineEpsilon * 2;
        for (auto [mesh, worst] :
             {std::pair{&adaptive, &worstAdaptive}, std::pair{&uniform, &worstUniform}}) {
            const double t = meshHit(*mesh, o, d);
            ASSERT_GT(t, 0);
            const double dist = std::abs(dot(o + d * t - p, n));
            *worst = std::max(*worst, dist);
            if (mesh == &adaptive) {
                worstAdaptiveOfBound = std::max(worstAdaptiveOfBound, dist / bound);
                ASSERT_LE(dist, bound + rounding) << o.x << " " << o.y;
            }
        }
    }
    std::printf(
        "[subdiv] near the feature (%d rays): adaptive within %.3g of the limit (%.3g "
        "of level %d's bound), uniform %.3g\n",
        near, worstAdaptive, worstAdaptiveOfBound, kLevel, worstUniform);
    EXPECT_GT(near, 50);
    // The same vertices as uniform level 4's there (the cells' diagonals may differ).
    EXPECT_LE(worstAdaptive, 2 * worstUniform);
    EXPECT_GT(worstUniform, 0);
}

// Every edge of a closed mesh joins exactly two triangles, which cross it in opposite
// directions: no cracks, no T-junctions. Vertices are compared by their float position (a sharp
// edge's two sides share points but not normals, as two vertices).
void expectClosedAndManifold(const glint::TriangleMesh& mesh, const std::string& what) {
    std::map<std::tuple<float, float, float>, uint32_t> pointOf;
    std::vector<uint32_t> point;
    for (const Vec3f& p : mesh.positions)
        point.push_back(
            pointOf.try_emplace({p.x, p.y, p.z}, uint32_t(pointOf.size())).first->second);
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t i = 0; i < mesh.indices.size(); i += 3)
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = point[mesh.indices[i + size_t(k)]],
                           b = point[mesh.indices[i + size_t((k + 1) % 3)]];
            ASSERT_NE(a, b) << what << ": a degenerate triangle";
            ++directed[{a, b}];
        }
    int open = 0;
    for (const auto& [edge, count] : directed)
        if (count != 1 || directed.count({edge.second, edge.first}) != 1 ||
            directed.at({edge.second, edge.first}) != 1)
            ++open;
    EXPECT_EQ(open, 0) << what << ": " << open << " of " << directed.size()
                       << " directed edges unmatched";
}

TEST(SubdivAdaptive, MeshIsCrackFree) {
    SubdivisionCage cage = cubeCage();
    // Semi-sharp creases are refined towards (transitions all along them), infinitely sharp
    // ones are patches of their own, and the corners are extraordinary.
    cage.creaseEdges = {0, 1, 1, 2, 4, 5, 5, 6};
    cage.creaseSharpness = {2.5f, 2.5f, 10, 10};
    // scenes/subdiv.json's creased cube: an infinitely sharp rim meeting semi-sharp edges.
    SubdivisionCage rim = cubeCage();
    rim.creaseEdges = {3, 7, 7, 6, 6, 2, 2, 3, 0, 4, 1, 5, 2, 6, 3, 7};
    rim.creaseSharpness = {10, 10, 10, 10, 2, 2, 2, 2};
    expectClosedAndManifold(subdiv::tessellatePatches(subdiv::LimitSurface(rim, 4, kLoc), 1),
                            "the creased rim");
    for (int level : {3, 4})
        for (int segments : {1, 3}) {
            const subdiv::LimitSurface surface(cage, level, kLoc);
            int transitions = 0;
            for (size_t i = 0; i < surface.patchCount(); ++i)
                transitions += surface.patch(i).transition != 0;
            EXPECT_GT(transitions, 0);
            expectClosedAndManifold(
                subdiv::tessellatePatches(surface, segments),
                "level " + std::to_string(level) + ", " + std::to_string(segments) + " segments");
        }
}

TEST(SubdivLimit, PatchBoundsHoldTheirPatches) {
    SubdivisionCage sectors = sectorCage();
    // An infinitely sharp crease along one ray and the boundary: regular patches with
    // boundary phantoms.
    sectors.creaseEdges = {0, 1, 1, 2};
    sectors.creaseSharpness = {10, 10};
    SubdivisionCage cube = cubeCage();
    cube.creaseEdges = {0, 1, 1, 2};
    cube.creaseSharpness = {1.5f, 10};
    for (const SubdivisionCage* cage : {&sectors, &cube}) {
        const subdiv::LimitSurface surface(*cage, 3, kLoc);
        constexpr int n = 12;
        double tightest = 1e30;
        for (size_t i = 0; i < surface.patchCount(); ++i) {
            const subdiv::LimitSurface::Patch& p = surface.patch(i);
            double margin = 1e30;
            for (int a = 0; a <= n; ++a)
                for (int b = 0; b <= n; ++b) {
                    const auto e =
                        surface.evaluate(i, p.u0 + p.size * a / n, p.v0 + p.size * b / n);
                    const Vec3d s = e.p;
                    // The evaluation's own rounding may put a point on the box a little out.
                    const double err = surface.errorBound(e.magnitude);
                    for (int k = 0; k < 3; ++k) {
                        ASSERT_GE(s[k], p.lower[k] - err) << "patch " << i;
                        ASSERT_LE(s[k], p.upper[k] + err) << "patch " << i;
                        margin = std::min({margin, s[k] - p.lower[k], p.upper[k] - s[k]});
                    }
                }
            tightest = std::min(tightest, margin);
        }
        // Some patch reaches its box (a boundary, a crease): the boxes are not loose everywhere.
        EXPECT_LT(tightest, 1e-9);
    }
}

// A pentagonal prism, pinched: its caps are faces of five corners, whose ptex faces are
// quarters of the face.
SubdivisionCage pentagonCage() {
    SubdivisionCage cage;
    cage.positions = {{1, 0, -1},           {0.31f, 0.95f, -1},  {-0.81f, 0.59f, -1},
                      {-0.81f, -0.59f, -1}, {0.31f, -0.95f, -1}, {0.5f, 0.2f, 1.2f},
                      {0.1f, 0.6f, 1},      {-0.5f, 0.3f, 1},    {-0.4f, -0.3f, 1.1f},
                      {0.2f, -0.5f, 1}};
    cage.faceSizes = {5, 5, 4, 4, 4, 4, 4};
    cage.indices = {4, 3, 2, 1, 0, 5, 6, 7, 8, 9, 0, 1, 6, 5, 1,
                    2, 7, 6, 2, 3, 8, 7, 3, 4, 9, 8, 4, 0, 5, 9};
    return cage;
}

// Newton's steps and the curvature take the derivatives at their word: on every B-spline
// patch, of quads and of n-gons alike, they are the position's (central differences, whose
// error is of the order of h^2 over the patch). OpenSubdiv's Gregory patches' are not: up to
// 2% off (it leaves out the derivative of their rational blend), which Newton's method
// survives (it converges on the residual, more slowly) and the hit's normal inherits.
TEST(SubdivLimit, DerivativesAreThePositionsDerivatives) {
    for (const SubdivisionCage& cage : {pentagonCage(), cubeCage()}) {
        const subdiv::LimitSurface surface(cage, 6, kLoc);
        double worst = 0, worstGregory = 0;
        for (size_t i = 0; i < surface.patchCount(); ++i) {
            const subdiv::LimitSurface::Patch& p = surface.patch(i);
            const double u = p.u0 + 0.3 * p.size, v = p.v0 + 0.6 * p.size, h = 1e-4 * p.size;
            const auto e = surface.evaluate(i, u, v);
            const Vec3d du = (surface.evaluate(i, u + h, v).p - surface.evaluate(i, u - h, v).p) /
                             (2 * h),
                        dv = (surface.evaluate(i, u, v + h).p - surface.evaluate(i, u, v - h).p) /
                             (2 * h);
            double& w = p.regular ? worst : worstGregory;
            w = std::max({w, length(du - e.du) / length(e.du), length(dv - e.dv) / length(e.dv)});
        }
        std::printf(
            "[subdiv] derivatives against central differences: B-spline patches %.2g, "
            "Gregory patches %.2g\n",
            worst, worstGregory);
        EXPECT_LT(worst, 1e-6);
    }
}

TEST(SubdivLimit, HitsLieOnTheLimitSurfaceAndOnTheRay) {
    for (bool creased : {false, true}) {
        SubdivisionCage cage = cubeCage();
        std::string creases;
        if (creased) {
            cage.creaseEdges = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6,
                                6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};
            cage.creaseSharpness.assign(12, 10);
            creases = R"(, "creases": [0,1, 1,2, 2,3, 3,0, 4,5, 5,6, 6,7, 7,4, 0,4, 1,5, 2,6, 3,7],
                          "crease_sharpness": [10])";
        }
        const subdiv::LimitSurface surface(cage, 10, kLoc);
        glint::SceneDescription desc = glint::test::loadScene(
            R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv",
                "method": "limit",
                "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
                "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])" +
            creases + "}]}");
        glint::EmbreeScene accel(desc);
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(-0.5f, 0.5f);
        double worstSurface = 0, worstRay = 0;
        for (int k = 0; k < 1000; ++k) {
            const Vec3f o = glint::test::randomUnit(rng) * 6.f;
            const Vec3f d = normalize(Vec3f{u(rng), u(rng), u(rng)} - o);
            glint::SurfaceHit hit;
            ASSERT_TRUE(accel.intersect({o, d}, 1e30f, &hit)) << k;
            const auto e = surface.evaluate(hit.primitiveId, hit.uv.x, hit.uv.y);
            // The uv is rounded to float: S moves by |S_u| du + |S_v| dv for it.
            const double uvRounding =
                (length(e.du) + length(e.dv)) * 2 * double(glint::kMachineEpsilon);
            const double err = length(Vec3d(hit.pError));
            const double onSurface = length(Vec3d(hit.p) - e.p);
            ASSERT_LE(onSurface, err + uvRounding) << k;
            const Vec3d po = Vec3d(hit.p) - Vec3d(o);
            const double offRay = length(cross(po, Vec3d(d))) / length(Vec3d(d));
            ASSERT_LE(offRay, err) << k;
            worstSurface = std::max(worstSurface, onSurface);
            worstRay = std::max(worstRay, offRay);
            ASSERT_GT(dot(Vec3d(hit.ng), Vec3d(hit.p)), 0) << "the normal points out";
            // Infinitely sharp edges keep the cube's faces flat: the limit is the cage there.
            if (creased) {
                ASSERT_NEAR(maxComponent(glint::abs(hit.p)), 1, err) << k;
            }
        }
        std::printf("[subdiv] limit hits (%s): within %.3g of S(u, v), %.3g of the ray\n",
                    creased ? "creased" : "smooth", worstSurface, worstRay);
    }
}

// Parallel rays straight down over the smooth cube: the limit method and Embree's at 64
// segments an edge hit and miss alike, but for rays within Embree's tessellation error of the
// silhouette.
TEST(SubdivLimit, SilhouettesAgreeWithEmbreeAtAHighRate) {
    const std::string cage =
        R"("positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
           "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5],
           "transform": [{"rotate_x": 30}, {"rotate_z": 20}])";
    auto scene = [&](const std::string& method) {
        return glint::test::loadScene(
            R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv", )" + method +
            ", " + cage + "}]}");
    };
    glint::SceneDescription limitDesc = scene(R"("method": "limit")");
    glint::SceneDescription embreeDesc = scene(R"("method": "embree", "rate": 64)");
    glint::EmbreeScene limit(limitDesc), embree(embreeDesc);
    constexpr int n = 200;
    int hits = 0, mismatches = 0, limitMisses = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec3f o{-1.2f + 2.4f * (i + 0.5f) / n, -1.2f + 2.4f * (j + 0.5f) / n, 5};
            glint::SurfaceHit a, b;
            const bool hitA = limit.intersect({o, {0, 0, -1}}, 1e30f, &a);
            const bool hitB = embree.intersect({o, {0, 0, -1}}, 1e30f, &b);
            hits += hitA;
            mismatches += hitA != hitB;
            // Embree's triangles are chords inside the convex limit surface: only it misses.
            limitMisses += hitB && !hitA;
        }
    std::printf("[subdiv] silhouettes: %d of %d rays hit, %d disagree with Embree at rate 64\n",
                hits, n * n, mismatches);
    EXPECT_GT(hits, n * n / 4);
    EXPECT_LE(mismatches * 1000, hits);
    EXPECT_EQ(limitMisses, 0);
}

}  // namespace
