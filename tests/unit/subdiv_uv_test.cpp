// SPDX-License-Identifier: Apache-2.0
// Face-varying uvs on the subdiv shape against OpenSubdiv's limit of the uv channel
// (Far::PatchTable's face-varying patches, evaluated in double): Embree's uv at a hit is the
// limit uv at the hit's (u, v) of its face, OpenSubdiv's refined triangles are within the
// level's bound of it, linear interpolation on per-face charts is exactly bilinear, textures
// follow the uvs, and bad uv arrays are errors naming their key.
#include "test_support.h"

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace OpenSubdiv;
using glint::Colour;
using glint::Vec2f;
using glint::Vec3f;

// The cube [-1, 1]^3 of subdiv_test.cpp.
const std::vector<int> kCubeIndices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                       3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
const float kCubeVertices[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                   {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr int kFaces = 6;

struct UvD {
    double u = 0, v = 0;
    void Clear(void* = nullptr) { u = v = 0; }
    void AddWithWeight(const UvD& s, double w) {
        u += w * s.u;
        v += w * s.v;
    }
};

// A uv layout of the cube: the uvs and each face corner's index into them.
struct Layout {
    std::vector<UvD> uvs;
    std::vector<int> indices;
};

// A smooth map of the vertices, on two charts: faces 0-2 read the first eight uvs and faces 3-5
// the second eight, shifted, so the edges between the two halves are seams that the modes
// interpolate differently (and the cube's corners on them are face-varying corners).
Layout twoCharts() {
    Layout l;
    for (int chart = 0; chart < 2; ++chart)
        for (const auto& p : kCubeVertices)
            l.uvs.push_back({0.5 + 0.3 * p[0] + 0.1 * p[2] + 0.37 * chart,
                             0.5 + 0.3 * p[1] - 0.05 * p[0] + 0.11 * chart});
    for (size_t c = 0; c < kCubeIndices.size(); ++c)
        l.indices.push_back(kCubeIndices[c] + (c / 4 >= 3 ? 8 : 0));
    return l;
}

// Each face its own chart [f, f + 1] x [0, 1], its corners at the chart's corners in the
// order of its (u, v): linear interpolation makes the uv (f + u, v), the face's parameters.
Layout faceCharts() {
    Layout l;
    for (int f = 0; f < kFaces; ++f)
        for (const UvD& c : {UvD{0, 0}, UvD{1, 0}, UvD{1, 1}, UvD{0, 1}}) {
            l.indices.push_back(int(l.uvs.size()));
            l.uvs.push_back({f + c.u, c.v});
        }
    return l;
}

// OpenSubdiv's limit of a layout's uvs on the cube, from its face-varying patch table.
class UvLimit {
  public:
    struct Eval {
        UvD uv, du, dv, duu, duv, dvv;
    };

    UvLimit(const Layout& layout, Sdc::Options::FVarLinearInterpolation mode) {
        std::vector<int> sizes(kFaces, 4);
        Far::TopologyDescriptor desc;
        desc.numVertices = 8;
        desc.numFaces = kFaces;
        desc.numVertsPerFace = sizes.data();
        desc.vertIndicesPerFace = kCubeIndices.data();
        Far::TopologyDescriptor::FVarChannel channel;
        channel.numValues = int(layout.uvs.size());
        channel.valueIndices = layout.indices.data();
        desc.numFVarChannels = 1;
        desc.fvarChannels = &channel;
        Sdc::Options options;
        options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
        options.SetFVarLinearInterpolation(mode);
        using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
        refiner_.reset(Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, options)));
        Far::PatchTableFactory::Options patchOptions;
        patchOptions.generateFVarTables = true;
        // Face-varying patches of the channel's own smoothness, not bilinear ones.
        patchOptions.generateFVarLegacyLinearPatches = false;
        refiner_->RefineAdaptive(patchOptions.GetRefineAdaptiveOptions());
        patches_.reset(Far::PatchTableFactory::Create(*refiner_, patchOptions));
        int refined = refiner_->GetNumFVarValuesTotal(0);
        values_.resize(size_t(refined) + size_t(patches_->GetNumLocalPointsFaceVarying(0)));
        std::copy(layout.uvs.begin(), layout.uvs.end(), values_.begin());
        Far::PrimvarRefinerReal<double> primvar(*refiner_);
        UvD* src = values_.data();
        for (int l = 1; l < refiner_->GetNumLevels(); ++l) {
            UvD* dst = src + refiner_->GetLevel(l - 1).GetNumFVarValues(0);
            primvar.InterpolateFaceVarying(l, src, dst, 0);
            src = dst;
        }
        if (patches_->GetNumLocalPointsFaceVarying(0) > 0)
            patches_->ComputeLocalPointValuesFaceVarying(values_.data(), values_.data() + refined,
                                                         0);
        map_ = std::make_unique<Far::PatchMap>(*patches_);
    }

    Eval at(int face, double u, double v) const {
        const Far::PatchTable::PatchHandle* h = map_->FindPatch(face, u, v);
        EXPECT_NE(h, nullptr);
        double w[6][20];
        patches_->EvaluateBasisFaceVarying(*h, u, v, w[0], w[1], w[2], w[3], w[4], w[5], 0);
        Far::ConstIndexArray cvs = patches_->GetPatchFVarValues(*h, 0);
        UvD out[6];
        for (int k = 0; k < 6; ++k)
            for (int i = 0; i < cvs.size(); ++i)
                out[k].AddWithWeight(values_[size_t(cvs[i])], w[k][i]);
        return {out[0], out[1], out[2], out[3], out[4], out[5]};
    }

    // The largest second derivative of the uv along a unit direction of (u, v) over the cell
    // [u0, u0 + h] x [v0, v0 + h] of `face`, sampled densely (|uv_uu| + |uv_uv| + |uv_vv|).
    double maxSecondDerivative(int face, double u0, double v0, double h) const {
        constexpr int n = 8;
        double m = 0;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                Eval e = at(face, std::clamp(u0 + h * i / n, 0.0, 1.0),
                            std::clamp(v0 + h * j / n, 0.0, 1.0));
                m = std::max(m, std::hypot(e.duu.u, e.duu.v) + std::hypot(e.duv.u, e.duv.v) +
                                    std::hypot(e.dvv.u, e.dvv.v));
            }
        return m;
    }

  private:
    std::unique_ptr<Far::TopologyRefiner> refiner_;
    std::unique_ptr<Far::PatchTable> patches_;
    std::vector<UvD> values_;
    std::unique_ptr<Far::PatchMap> map_;
};

std::string uvJson(const Layout& l, const std::string& mode) {
    std::string uvs, indices;
    char buf[64];
    for (const UvD& uv : l.uvs) {
        std::snprintf(buf, sizeof buf, "%s%.17g, %.17g", uvs.empty() ? "" : ", ", uv.u, uv.v);
        uvs += buf;
    }
    for (int i : l.indices) indices += (indices.empty() ? "" : ", ") + std::to_string(i);
    return R"(, "uvs": [)" + uvs + R"(], "uv_indices": [)" + indices +
           R"(], "uv_interpolation": ")" + mode + "\"";
}

glint::SceneDescription cube(const std::string& extra) {
    return glint::test::loadScene(R"({"camera": {"type": "perspective"}, "shapes": [
        {"type": "subdiv",
         "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
         "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])" +
                                  extra + "}]}");
}

// Rays from all around at the cube's inside: they hit every face, near its edges and corners
// too.
std::vector<glint::Ray> raysAtTheCube(int count) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-0.5f, 0.5f);
    std::vector<glint::Ray> rays;
    for (int k = 0; k < count; ++k) {
        Vec3f o = glint::test::randomUnit(rng) * 6.f;
        Vec3f target{u(rng), u(rng), u(rng)};
        rays.push_back({o, normalize(target - o)});
    }
    return rays;
}

double distance(const Vec2f& a, const UvD& b) {
    return std::hypot(double(a.x) - b.u, double(a.y) - b.v);
}

struct Mode {
    const char* name;
    Sdc::Options::FVarLinearInterpolation osd;
};
const Mode kModes[] = {{"none", Sdc::Options::FVAR_LINEAR_NONE},
                       {"corners_only", Sdc::Options::FVAR_LINEAR_CORNERS_ONLY},
                       {"corners_plus1", Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1},
                       {"corners_plus2", Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2},
                       {"boundaries", Sdc::Options::FVAR_LINEAR_BOUNDARIES},
                       {"all", Sdc::Options::FVAR_LINEAR_ALL}};

// Embree evaluates a bicubic patch of uvs below 2 in float: some 24 roundings deep, each
// relative, so its uv is within gamma(24) * 2 of the exact value of the same patch.
const double kPatchRounding = double(glint::gamma(24)) * 2;

// Embree's uv at a hit is OpenSubdiv's limit uv at the hit's (u, v) of its face, which the same
// cage without uvs reports as the hit's uv (the uvs change nothing of the surface). Embree's
// modes are three of OpenSubdiv's six (the others are errors: BadUvArraysAreErrors...).
TEST(SubdivUv, EmbreeUvIsOpenSubdivsLimitUvAtTheHit) {
    const Layout layout = twoCharts();
    glint::SceneDescription plainDesc = cube(R"(, "rate": 16)");
    glint::EmbreeScene plain(plainDesc);
    const std::vector<glint::Ray> rays = raysAtTheCube(3000);
    const UvLimit linear(layout, Sdc::Options::FVAR_LINEAR_ALL);
    double cornersVsAll = 0;
    for (const Mode& mode : kModes) {
        if (mode.osd != Sdc::Options::FVAR_LINEAR_CORNERS_ONLY &&
            mode.osd != Sdc::Options::FVAR_LINEAR_BOUNDARIES &&
            mode.osd != Sdc::Options::FVAR_LINEAR_ALL)
            continue;
        const UvLimit limit(layout, mode.osd);
        glint::SceneDescription desc = cube(R"(, "rate": 16)" + uvJson(layout, mode.name));
        glint::EmbreeScene accel(desc);
        double worst = 0;
        for (const glint::Ray& ray : rays) {
            glint::SurfaceHit where, hit;
            ASSERT_TRUE(plain.intersect(ray, 1e30f, &where));
            ASSERT_TRUE(accel.intersect(ray, 1e30f, &hit));
            ASSERT_EQ(hit.primitiveId, where.primitiveId);
            const int face = int(where.primitiveId);
            const double u = double(where.uv.x), v = double(where.uv.y);
            worst = std::max(worst, distance(hit.uv, limit.at(face, u, v).uv));
            if (mode.osd == Sdc::Options::FVAR_LINEAR_CORNERS_ONLY)
                cornersVsAll = std::max(cornersVsAll, distance(hit.uv, linear.at(face, u, v).uv));
        }
        std::printf("[subdiv uv] embree %-12s: uv within %.3g of OpenSubdiv's limit uv\n",
                    mode.name, worst);
        EXPECT_LE(worst, kPatchRounding) << mode.name;
    }
    // The modes differ by far more than that on this layout: the comparison tells them apart.
    std::printf("[subdiv uv] embree corners_only against all: up to %.3g apart\n", cornersVsAll);
    EXPECT_GT(cornersVsAll, 1e3 * kPatchRounding);
}

// OpenSubdiv's refinement puts the limit uv on every vertex of its triangles, and a hit's uv is
// their linear interpolation: within the level's bound of the limit uv at the hit's parameters.
// Those come from the same cage with a chart per face (uv (f + u, v) at (u, v) of face f, see
// LinearUvOnFaceChartsIsExactlyBilinear), whose triangles are the same. As in subdiv_test's
// rate bound: a triangle of a cell h wide is within M h^2 of a function whose second
// derivative is at most M there, at the same parameters.
TEST(SubdivUv, OpenSubdivUvIsWithinTheLevelsBoundOfTheLimitUv) {
    const Layout layout = twoCharts();
    const std::vector<glint::Ray> rays = raysAtTheCube(1500);
    for (int level : {2, 4}) {
        const std::string osd = R"(, "method": "osd", "level": )" + std::to_string(level);
        glint::SceneDescription chartsDesc = cube(osd + uvJson(faceCharts(), "all"));
        glint::EmbreeScene charts(chartsDesc);
        const double h = std::ldexp(1.0, -level);
        for (const Mode& mode : kModes) {
            const UvLimit limit(layout, mode.osd);
            glint::SceneDescription desc = cube(osd + uvJson(layout, mode.name));
            glint::EmbreeScene accel(desc);
            double worst = 0, worstOfBound = 0;
            for (const glint::Ray& ray : rays) {
                glint::SurfaceHit where, hit;
                ASSERT_TRUE(charts.intersect(ray, 1e30f, &where));
                ASSERT_TRUE(accel.intersect(ray, 1e30f, &hit));
                ASSERT_EQ(hit.primitiveId, where.primitiveId);
                const int face = std::min(int(where.uv.x), kFaces - 1);
                const double u = std::clamp(double(where.uv.x) - face, 0.0, 1.0),
                             v = std::clamp(double(where.uv.y), 0.0, 1.0);
                const double d = distance(hit.uv, limit.at(face, u, v).uv);
                const double u0 = std::min(std::floor(u / h) * h, 1 - h),
                             v0 = std::min(std::floor(v / h) * h, 1 - h);
                const double bound = limit.maxSecondDerivative(face, u0, v0, h) * h * h;
                worst = std::max(worst, d);
                worstOfBound = std::max(worstOfBound, d / (bound + kPatchRounding));
                ASSERT_LE(d, bound + kPatchRounding) << mode.name << " level " << level << " face "
                                                     << face << " at " << u << ", " << v;
            }
            std::printf(
                "[subdiv uv] osd level %d %-13s: uv within %.3g of the limit uv, at most %.2f "
                "of the bound\n",
                level, mode.name, worst, worstOfBound);
        }
    }
}

// With "all" (linear) interpolation on per-face charts the limit uv is the bilinear map of the
// chart, (f + u, v) at (u, v) of face f: Embree's rtcInterpolate gives it at the hit, and
// OpenSubdiv's refinement puts it on every vertex of the triangles, each face's grid its own
// (split from its neighbours' at the seams).
TEST(SubdivUv, LinearUvOnFaceChartsIsExactlyBilinear) {
    const Layout charts = faceCharts();
    glint::SceneDescription plainDesc = cube(R"(, "rate": 8)");
    glint::SceneDescription desc = cube(R"(, "rate": 8)" + uvJson(charts, "all"));
    glint::EmbreeScene plain(plainDesc), accel(desc);
    double worst = 0;
    for (const glint::Ray& ray : raysAtTheCube(2000)) {
        glint::SurfaceHit where, hit;
        ASSERT_TRUE(plain.intersect(ray, 1e30f, &where));
        ASSERT_TRUE(accel.intersect(ray, 1e30f, &hit));
        ASSERT_EQ(hit.primitiveId, where.primitiveId);
        UvD expected{double(where.primitiveId) + double(where.uv.x), double(where.uv.y)};
        worst = std::max(worst, distance(hit.uv, expected));
    }
    std::printf("[subdiv uv] embree bilinear charts: within %.3g of (f + u, v)\n", worst);
    // A bilinear blend of chart corners up to 6 in float, and the sum f + u rounded.
    EXPECT_LE(worst, double(glint::gamma(8)) * kFaces);

    for (int level : {1, 3}) {
        std::string json = R"({"positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],
            [1,-1,1],[1,1,1],[-1,1,1]], "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3,
            1,2,6,5], "method": "osd", "level": )" +
                           std::to_string(level);
        auto shape = std::dynamic_pointer_cast<glint::Shape>(glint::test::createObject(
            glint::Kind::Shape, "subdiv", json + uvJson(charts, "all") + "}"));
        auto smooth = std::dynamic_pointer_cast<glint::Shape>(
            glint::test::createObject(glint::Kind::Shape, "subdiv", json + "}"));
        ASSERT_TRUE(shape && smooth);
        const glint::TriangleMesh& mesh = *shape->nativeGeometry().mesh;
        const glint::TriangleMesh& plainMesh = *smooth->nativeGeometry().mesh;
        const size_t n = size_t(1) << level;  // segments along a face's edge
        // Without uvs the refined cube is closed: V = E - F + 2 with F = 6 n^2, E = 12 n^2.
        EXPECT_EQ(plainMesh.positions.size(), 6 * n * n + 2) << level;
        EXPECT_TRUE(plainMesh.uvs.empty());
        // With a chart per face every face keeps its own (n + 1)^2 grid.
        EXPECT_EQ(mesh.positions.size(), 6 * (n + 1) * (n + 1)) << level;
        ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
        for (const Vec2f& uv : mesh.uvs) {
            // A grid point of its chart: (f + i / n, j / n), exactly (dyadic, so in float too).
            float i = uv.x * float(n), j = uv.y * float(n);
            EXPECT_EQ(i, std::round(i)) << uv.x;
            EXPECT_EQ(j, std::round(j)) << uv.y;
            EXPECT_GE(uv.x, 0);
            EXPECT_LE(uv.x, kFaces);
        }
        // Each triangle's corners lie on one chart.
        for (size_t t = 0; t < mesh.indices.size(); t += 3) {
            float lo = 1e30f, hi = -1e30f;
            for (size_t k = 0; k < 3; ++k) {
                lo = std::min(lo, mesh.uvs[mesh.indices[t + k]].x);
                hi = std::max(hi, mesh.uvs[mesh.indices[t + k]].x);
            }
            EXPECT_LE(hi - lo, 1.f / float(n)) << t;
        }
    }
}

// A checker texture over uv follows the face-varying uvs: each pixel whose neighbours' hits
// (two pixels all round) lie on the same square as its own is that square's colour, and the squares
// are those of the uvs, not of the faces' own parameters.
TEST(SubdivUv, TexturesFollowTheUvs) {
    const Layout layout = twoCharts();
    constexpr int kWidth = 128, kHeight = 96;
    constexpr float kScale = 4;
    const Colour a{1, 0, 0}, b{0, 0, 1};
    for (const char* method : {R"(, "method": "embree", "rate": 16)", R"(, "method": "osd")"}) {
        auto scene = [&](const std::string& uvs) {
            return glint::test::loadScene(
                R"({"render": {"resolution": [128, 96], "threads": 1},
                "camera": {"type": "perspective", "position": [3.2, 2.6, 4.1], "look_at": [0, 0, 0]},
                "integrator": {"type": "whitted"}, "ambient_light": [1, 1, 1],
                "materials": [{"name": "m", "type": "classic", "ambient": 1, "diffuse": 0,
                  "pigment": {"type": "checker", "scale": 4, "colour_a": [1, 0, 0],
                              "colour_b": [0, 0, 1]}}],
                "shapes": [{"type": "subdiv", "material": "m",
                 "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
                 "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])" +
                std::string(method) + uvs + "}]}");
        };
        glint::SceneDescription desc = scene(uvJson(layout, "all"));
        glint::RenderResult image = glint::test::render(desc);
        glint::EmbreeScene accel(desc);
        glint::SceneDescription plainDesc = scene("");
        glint::EmbreeScene plain(plainDesc);
        auto square = [&](const glint::EmbreeScene& s, int x, int y) -> int64_t {
            glint::Ray ray =
                desc.camera->generateRay({float(x) + 0.5f, float(y) + 0.5f}, kWidth, kHeight);
            glint::SurfaceHit hit;
            if (!s.intersect(ray, 1e30f, &hit)) return -1;
            return int64_t(std::floor(hit.uv.x * kScale)) * 1000 +
                   int64_t(std::floor(hit.uv.y * kScale));
        };
        int checked = 0, otherThanFaces = 0;
        // The lookup's box reaches a pixel's uv step along each axis of uv: two pixels all
        // round on one square keep it inside.
        auto inside = [&](int x, int y, int64_t sq) {
            for (int j = -2; j <= 2; ++j)
                for (int i = -2; i <= 2; ++i)
                    if (square(accel, x + i, y + j) != sq) return false;
            return true;
        };
        for (int y = 2; y + 2 < kHeight; ++y)
            for (int x = 2; x + 2 < kWidth; ++x) {
                int64_t sq = square(accel, x, y);
                if (sq < 0 || !inside(x, y, sq)) continue;
                ++checked;
                const bool even = (sq / 1000 + sq % 1000) % 2 == 0;
                EXPECT_EQ(glint::test::pixel(image.image, x, y), even ? a : b)
                    << method << " pixel " << x << "," << y;
                int64_t faces = square(plain, x, y);
                otherThanFaces += (faces / 1000 + faces % 1000) % 2 != (sq / 1000 + sq % 1000) % 2;
            }
        std::printf(
            "[subdiv uv] %s: %d pixels inside a square, %d of another colour than the "
            "faces' own (u, v) would give\n",
            method, checked, otherThanFaces);
        EXPECT_GT(checked, 250) << method;
        EXPECT_GT(otherThanFaces, checked / 5) << method;
    }
}

// The error of loading the cube with `extra` (on line 6 of the scene).
std::string cubeError(const std::string& extra) {
    return glint::test::errorOf([&] {
        glint::test::loadScene(R"({"camera": {"type": "perspective"},
 "shapes": [
{"type": "subdiv",
 "positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
 "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5],
 )" + extra + "}]}");
    });
}

TEST(SubdivUv, BadUvArraysAreErrorsNamingTheKey) {
    auto expect = [](const std::string& error, const std::string& key, const std::string& what) {
        EXPECT_NE(error.find("test-scene.json:6:"), std::string::npos) << error;
        EXPECT_NE(error.find(key), std::string::npos) << error;
        EXPECT_NE(error.find(what), std::string::npos) << error;
    };
    const std::string quads =
        R"("uv_indices": [0,1,2,3, 0,1,2,3, 0,1,2,3, 0,1,2,3, 0,1,2,3, 0,1,2,)";
    expect(cubeError(R"("uvs": [0,0, 1,0, 1,1, 0,1], )" + quads + "9]"), "uv_indices",
           "face 5 uses uv 9, out of range (4 uvs)");
    expect(cubeError(R"("uvs": [0,0, 1,0, 1,1, 0,1], "uv_indices": [0, 1, 2])"), "uv_indices",
           "needs one uv index per face corner (24), got 3");
    expect(cubeError(R"("uvs": [0,0, 1,0, 1])"), "uvs", "needs (u, v) pairs, got 5 numbers");
    expect(cubeError(R"("uvs": [0,0, 1,0, 1,1, 0,1])"), "uvs",
           "needs one (u, v) pair per cage vertex (8), got 4");
    expect(cubeError(R"("uv_indices": [0, 1, 2])"), "uv_indices", "no \"uvs\" are given");
    expect(cubeError(R"("uvs": [0,0, 1,0, 1,1, 0,1], )" + quads +
                     R"(3], "uv_interpolation": "linear")"),
           "uv_interpolation", "must be \"none\"");
    for (const char* mode : {"none", "corners_plus1", "corners_plus2"})
        expect(cubeError(R"("uvs": [0,0, 1,0, 1,1, 0,1], )" + quads +
                         R"(3], "uv_interpolation": ")" + mode + "\""),
               "uv_interpolation", "no match in Embree's subdivision modes");
    // OpenSubdiv has all six.
    EXPECT_EQ(cubeError(R"("method": "osd", "uvs": [0,0, 1,0, 1,1, 0,1], )" + quads +
                        R"(3], "uv_interpolation": "corners_plus2")"),
              "no error");
}

// An OBJ cage's vt statements, named by its faces' corners, are its face-varying uvs: the same
// surface and uvs as the inline arrays, and bad references errors at the file's line.
TEST(SubdivUv, ObjCageUvsAreItsTextureCoordinates) {
    const Layout charts = faceCharts();
    std::string obj;
    for (const auto& p : kCubeVertices)
        obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " +
               std::to_string(p[2]) + "\n";
    char line[64];
    for (const UvD& uv : charts.uvs) {
        std::snprintf(line, sizeof line, "vt %.17g %.17g\n", uv.u, uv.v);
        obj += line;
    }
    for (size_t c = 0; c < kCubeIndices.size(); ++c) {
        std::snprintf(line, sizeof line, "%s %d/%d/1%s", c % 4 == 0 ? "f" : "", kCubeIndices[c] + 1,
                      charts.indices[c] + 1, c % 4 == 3 ? "\n" : "");
        obj += line;
    }
    std::string dir = glint::test::makeTempDir();
    glint::test::writeFile(dir + "/cube.obj", obj + "vn 0 0 1\n");
    glint::SceneDescription fromObj = glint::test::loadScene(
        R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv", "file": "cube.obj"}]})",
        dir);
    glint::SceneDescription inlineDesc = cube(uvJson(charts, "all"));
    glint::EmbreeScene a(fromObj), b(inlineDesc);
    for (const glint::Ray& ray : raysAtTheCube(500)) {
        glint::SurfaceHit ha, hb;
        ASSERT_TRUE(a.intersect(ray, 1e30f, &ha));
        ASSERT_TRUE(b.intersect(ray, 1e30f, &hb));
        EXPECT_EQ(ha.p, hb.p);
        EXPECT_EQ(ha.uv.x, hb.uv.x);
        EXPECT_EQ(ha.uv.y, hb.uv.y);
    }
    auto objError = [&](const std::string& text) {
        glint::test::writeFile(dir + "/bad.obj", text);
        return glint::test::errorOf([&] {
            glint::test::loadScene(
                R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv", "file": "bad.obj"}]})",
                dir);
        });
    };
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n";
    std::string e = objError(triangle + "f 1/1 2/2 3/3\n");
    EXPECT_NE(e.find("bad.obj:6:13"), std::string::npos) << e;
    EXPECT_NE(e.find("texture coordinate index 3 is out of range (2 defined)"), std::string::npos)
        << e;
    e = objError(triangle + "f 1/1 2/2 3\n");
    EXPECT_NE(e.find("bad.obj:6:"), std::string::npos) << e;
    EXPECT_NE(e.find("some corners of the face give a texture coordinate"), std::string::npos) << e;
    e = objError(triangle + "v 1 1 0\nf 1/1 2/2 3/1\nf 2 4 3\n");
    EXPECT_NE(e.find("bad.obj:8:"), std::string::npos) << e;
    EXPECT_NE(e.find("an earlier face's do"), std::string::npos) << e;
    std::filesystem::remove_all(dir);
}

}  // namespace
