// SPDX-License-Identifier: Apache-2.0
// The subdiv shape's open cages (holes, boundaries, corners) under Embree against OpenSubdiv's
// exact limit surface (Far::PatchTable, evaluated in double): every hit lies within its
// tessellation rate's bound of the limit point at the same (face, u, v), and Embree and the
// limit method hit and miss alike. Embree's hole buffer takes a face out of the topology, where
// OpenSubdiv's hole only stops it being drawn: passed that way the open prism's sides were 0.52
// off (issue 11). Embree's smooth one-face corners under "edge_only" are a known difference.
#include "test_support.h"

#include "subdiv/limit_surface.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;
using LimitSurface = glint::shapes::subdiv::LimitSurface;

const glint::FileLoc kLoc{"test", 1, 1};

// Embree's (u, v) on `face` as OpenSubdiv's ptex face and its (u, v): a quad is one ptex face;
// any other face has one per corner (its quarter after one step), which Embree encodes as
// subpatch i = 4 h + l in U = 2 l + u + 0.5, V = 2 h + v + 0.5 (RTC_GEOMETRY_TYPE_SUBDIVISION).
struct PtexPoint {
    int face;
    double u, v;
    bool quad;
};

PtexPoint ptexOf(const glint::SubdivisionCage& cage, uint32_t face, float U, float V) {
    int base = 0;
    for (uint32_t f = 0; f < face; ++f) base += cage.faceSizes[f] == 4 ? 1 : int(cage.faceSizes[f]);
    if (cage.faceSizes[face] == 4) return {base, double(U), double(V), true};
    const int l = int(std::floor(0.5 * double(U))), h = int(std::floor(0.5 * double(V)));
    return {base + 4 * h + l, double(U) - 2 * l - 0.5, double(V) - 2 * h - 0.5, false};
}

glint::SceneDescription cageScene(const std::string& method, const std::string& cage) {
    return glint::test::loadScene(
        R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv", )" + method + ", " +
        cage + "}]}");
}

const glint::SubdivisionCage& cageOf(const glint::SceneDescription& desc) {
    const glint::SubdivisionCage* cage = desc.shapes.at(0).shape->nativeGeometry().cage;
    if (!cage) throw std::runtime_error("the subdiv shape gave no cage");
    return *cage;
}

struct Agreement {
    int rays = 0, hits = 0;
    int offSurface = 0;      // hits where OpenSubdiv has no surface (a hole, a boundary face)
    int outsideBound = 0;    // hits farther from the limit point than the rate's bound
    int limitDisagrees = 0;  // rays the limit method hits and Embree misses, or the reverse
    double worst = 0, worstOfBound = 0;
};

// Random rays from a sphere about the cage at its box. A hit at (face, u, v) is compared with
// the limit point there: Embree dices a quad's (u, v) into rate x rate cells (an n-gon's
// quarters into rate/2 x rate/2, half its edges each) and splits each into triangles whose
// corners lie on the surface; by Taylor about the hit's parameter the first-order terms cancel,
// and a triangle lies within M h^2 of the surface at the same parameter (M: the cell's largest
// second derivative, h its side; subdiv_test.cpp's rateBound).
Agreement agreement(const std::string& cage, float rate, int rays, const LimitSurface* limit,
                    const glint::EmbreeScene* limitMethod) {
    glint::SceneDescription desc =
        cageScene(R"("method": "embree", "rate": )" + std::to_string(rate), cage);
    const glint::SubdivisionCage& c = cageOf(desc);
    glint::EmbreeScene accel(desc);
    Vec3f lo = c.positions[0], hi = lo;
    for (const Vec3f& p : c.positions) lo = min(lo, p), hi = max(hi, p);
    const Vec3f centre = (lo + hi) * 0.5f, half = (hi - lo) * 0.5f;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1, 1);
    Agreement a;
    for (; a.rays < rays; ++a.rays) {
        const Vec3f o = centre + glint::test::randomUnit(rng) * 6.f;
        const Vec3f target =
            centre + Vec3f{unit(rng) * half.x, unit(rng) * half.y, unit(rng) * half.z};
        const glint::Ray ray{o, normalize(target - o)};
        glint::SurfaceHit hit, limitHit;
        const bool hits = accel.intersect(ray, 1e30f, &hit);
        if (limitMethod) a.limitDisagrees += hits != limitMethod->intersect(ray, 1e30f, &limitHit);
        if (!hits) continue;
        ++a.hits;
        const PtexPoint x = ptexOf(c, hit.primitiveId, hit.uv.x, hit.uv.y);
        LimitSurface::Eval e;
        if (!limit->at(x.face, x.u, x.v, &e)) {
            ++a.offSurface;
            continue;
        }
        const double h = (x.quad ? 1.0 : 2.0) / double(rate);
        const double u0 = std::floor(x.u / h) * h, v0 = std::floor(x.v / h) * h;
        double M = 0;
        for (int i = 0; i <= 8; ++i)
            for (int j = 0; j <= 8; ++j) {
                LimitSurface::Eval s;
                if (limit->at(x.face, std::clamp(u0 + h * i / 8, 0.0, 1.0),
                              std::clamp(v0 + h * j / 8, 0.0, 1.0), &s))
                    M = std::max(M, length(s.duu) + length(s.duv) + length(s.dvv));
            }
        const double d = length(Vec3d(hit.p) - e.p);
        const double bound = M * h * h + length(Vec3d(hit.pError));
        a.worst = std::max(a.worst, d);
        a.worstOfBound = std::max(a.worstOfBound, d / bound);
        a.outsideBound += d > bound;
    }
    return a;
}

const char* kPrismPositions =
    R"("positions": [[1,-1,0],[-0.5,-1,0.866],[-0.5,-1,-0.866],[1,1,0],[-0.5,1,0.866],
                     [-0.5,1,-0.866]])";

// scenes/subdiv.json's open prism: two triangles and three quads, the top a hole.
std::string prismWithHole() {
    return std::string(kPrismPositions) +
           R"(, "face_sizes": [3, 3, 4, 4, 4], "indices": [0,1,2, 3,5,4, 0,3,4,1, 1,4,5,2, 2,5,3,0],
              "holes": [1])";
}

// The same without its top: a boundary where the hole was.
std::string prismWithoutTop(const char* boundary) {
    return std::string(kPrismPositions) +
           R"(, "face_sizes": [3, 4, 4, 4], "indices": [0,1,2, 0,3,4,1, 1,4,5,2, 2,5,3,0],
              "boundary": ")" +
           boundary + "\"";
}

// An n x n grid of quads over [-1, 1]^2, bent in z so that it is curved everywhere; its four
// corner vertices have one face each.
std::string grid(int n, const char* boundary) {
    std::string pos = R"("positions": [)", idx = R"("indices": [)";
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = float(i) / float(n) * 2 - 1, y = float(j) / float(n) * 2 - 1;
            const float z = 0.3f * std::sin(2.f * x) * std::cos(1.5f * y);
            pos += '[';
            pos += std::to_string(x) + ',' + std::to_string(y) + ',' + std::to_string(z);
            pos += "],";
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i;
            for (int c : {a, a + 1, a + n + 2, a + n + 1}) {
                idx += std::to_string(c);
                idx += ',';
            }
        }
    pos.back() = ']';
    idx.back() = ']';
    return pos + ", " + idx + R"(, "boundary": ")" + boundary + "\"";
}

LimitSurface limitOf(const std::string& cage) {
    glint::SceneDescription desc = cageScene(R"("method": "embree")", cage);
    return LimitSurface(cageOf(desc), 10, kLoc);
}

TEST(SubdivBoundary, EmbreeHitsOnOpenCagesLieWithinTheRateBoundOfTheLimitSurface) {
    struct Case {
        const char* name;
        std::string cage;
    };
    const std::vector<Case> cases = {
        {"prism, top a hole", prismWithHole()},
        {"prism without its top", prismWithoutTop("edge_and_corner")},
        {"prism without its top, edge_only", prismWithoutTop("edge_only")},
        {"3x3 grid, edge_and_corner", grid(3, "edge_and_corner")},
        {"3x3 grid, none", grid(3, "none")},
        {"3x3 grid, centre a hole", grid(3, "edge_and_corner") + R"(, "holes": [4])"},
        {"one quad, edge_and_corner", grid(1, "edge_and_corner")},
    };
    for (const Case& c : cases) {
        const LimitSurface limit = limitOf(c.cage);
        glint::SceneDescription limitDesc = cageScene(R"("method": "limit")", c.cage);
        const glint::EmbreeScene limitMethod(limitDesc);
        for (float rate : {4.f, 16.f, 64.f}) {
            // At rate 4 the chords cut the silhouettes by a few percent of the rays: hit and
            // miss are compared from 16 on.
            const Agreement a =
                agreement(c.cage, rate, 2000, &limit, rate >= 16 ? &limitMethod : nullptr);
            std::printf(
                "[subdiv] %s, rate %g: %d of %d rays hit, within %.3g of the limit surface (%.2f "
                "of the bound)",
                c.name, double(rate), a.hits, a.rays, a.worst, a.worstOfBound);
            if (rate >= 16) std::printf(", %d disagree with the limit method", a.limitDisagrees);
            std::printf("\n");
            EXPECT_GT(a.hits, a.rays / 10) << c.name;
            EXPECT_EQ(a.offSurface, 0) << c.name << ", rate " << rate;
            EXPECT_EQ(a.outsideBound, 0) << c.name << ", rate " << rate;
            // Rays within the dicing's error of a silhouette or the hole's rim may part.
            EXPECT_LE(a.limitDisagrees * 200, a.hits) << c.name;
            // The bound is not vacuous: the dicing's distance is of its order.
            EXPECT_GT(a.worstOfBound, 1.0 / 16) << c.name << ", rate " << rate;
        }
    }
}

// The hole is still a face to Embree, whose hits the filters reject: camera and shadow rays go
// through it, placed once and instanced alike, and under any material.
TEST(SubdivBoundary, CameraAndShadowRaysPassThroughTheHole) {
    for (const char* placing :
         {R"("transform": [{"translate": [3, 0, 0]}])",
          R"("instances": [[{"translate": [3, 0, 0]}], [{"translate": [-3, 0, 0]}]])"}) {
        glint::SceneDescription desc = cageScene(
            R"("method": "embree", "rate": 16, )" + std::string(placing), prismWithHole());
        const glint::EmbreeScene accel(desc);
        for (float x : {3.f, -3.f}) {
            if (x < 0 && std::string(placing).find("instances") == std::string::npos) continue;
            // Down the prism's axis: in through the top (y = 1), onto the bottom cap's inside.
            const glint::Ray down{{x, 5, 0}, {0, -1, 0}};
            glint::SurfaceHit hit;
            ASSERT_TRUE(accel.intersect(down, 1e30f, &hit)) << placing;
            EXPECT_EQ(hit.primitiveId, 0u) << placing;
            EXPECT_LT(hit.p.y, 0) << placing;
            // To the middle of the inside, unblocked; on through the bottom, blocked.
            EXPECT_EQ(accel.transmittance(down, 5), glint::Colour(1)) << placing;
            EXPECT_EQ(accel.transmittance(down, 7), glint::Colour(0)) << placing;
        }
    }
}

// OpenSubdiv's "edge_only" smooths a vertex of one face as a crease vertex (its two boundary
// edges are the crease); Embree's SMOOTH_BOUNDARY, its counterpart, makes a different surface
// about such a corner that a finer rate does not bring nearer. Without such corners (the prism
// above) the two agree. Measured, so that the README's figures stay true.
TEST(SubdivBoundary, EmbreesSmoothCornersAreNotOpenSubdivsEdgeOnlyCorners) {
    for (int n : {1, 3}) {
        const std::string cage = grid(n, "edge_only");
        const LimitSurface limit = limitOf(cage);
        const Agreement a = agreement(cage, 64, 2000, &limit, nullptr);
        std::printf(
            "[subdiv] %dx%d grid, edge_only, rate 64: %d of %d hits beyond the bound, up to %.3g "
            "(%.0f times the bound) from the limit surface\n",
            n, n, a.outsideBound, a.hits, a.worst, a.worstOfBound);
        EXPECT_EQ(a.offSurface, 0);
        EXPECT_GT(a.outsideBound, 0) << n;
        // Under 1% of the 2-wide grid: a difference of rules at the corner, not another surface.
        EXPECT_LT(a.worst, 0.02) << n;
        EXPECT_GT(a.worst, 0.002) << n;
    }
}

}  // namespace
