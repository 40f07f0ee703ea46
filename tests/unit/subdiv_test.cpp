// SPDX-License-Identifier: Apache-2.0
// The subdiv shape against OpenSubdiv's exact limit surface (Far::PatchTable, evaluated in
// double): Embree's hits lie within the bound its tessellation rate gives, an infinitely sharp
// crease keeps a cube's edge, a smooth cube's faces move in by what OpenSubdiv says, and bad
// cages are errors at file:line.
#include "test_support.h"

#include "accel/tessellation_rate.h"
#include "subdiv/limit_surface.h"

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

using glint::Vec3d;
using glint::Vec3f;

// The cube [-1, 1]^3: 8 vertices, 6 quads counter-clockwise from outside, 12 edges.
const std::vector<Vec3d> kCubeVertices = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
const std::vector<int> kCubeIndices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                       3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5};
const std::vector<int> kCubeEdges = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6,
                                     6, 7, 7, 4, 0, 4, 1, 5, 2, 6, 3, 7};
constexpr int kTopFace = 1;  // +z: u runs along +x, v along +y

const char* kCubeJson =
    R"("positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
       "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5])";
const char* kAllEdgesCreased =
    R"(, "creases": [0,1, 1,2, 2,3, 3,0, 4,5, 5,6, 6,7, 7,4, 0,4, 1,5, 2,6, 3,7],
       "crease_sharpness": [10])";

// OpenSubdiv's limit surface of the cube cage, from its feature-adaptive patch table (the
// plugin's own, subdiv/limit_surface.h, isolated as deep as OpenSubdiv goes).
class CubeLimit {
  public:
    using Eval = glint::shapes::subdiv::LimitSurface::Eval;

    explicit CubeLimit(bool creased) : surface_(cage(creased), 10, {"cube", 1, 1}) {}

    Eval at(int face, double u, double v) const {
        Eval e;
        EXPECT_TRUE(surface_.at(face, u, v, &e));
        return e;
    }

    // The largest |P_uu| + |P_uv| + |P_vv| over the cell [u0, u0 + h] x [v0, v0 + h] of
    // `face`, sampled densely: it bounds the second derivative along any unit direction in
    // (u, v) there.
    double maxSecondDerivative(int face, double u0, double v0, double h) const {
        constexpr int n = 8;
        double m = 0;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j) {
                Eval e = at(face, std::clamp(u0 + h * i / n, 0.0, 1.0),
                            std::clamp(v0 + h * j / n, 0.0, 1.0));
                m = std::max(m, length(e.duu) + length(e.duv) + length(e.dvv));
            }
        return m;
    }

  private:
    static glint::SubdivisionCage cage(bool creased) {
        glint::SubdivisionCage c;
        for (const Vec3d& p : kCubeVertices) c.positions.push_back(Vec3f(p));
        c.indices.assign(kCubeIndices.begin(), kCubeIndices.end());
        c.faceSizes.assign(6, 4);
        if (creased) {
            c.creaseEdges.assign(kCubeEdges.begin(), kCubeEdges.end());
            c.creaseSharpness.assign(12, glint::SubdivisionCage::kInfiniteSharpness);
        }
        return c;
    }
    glint::shapes::subdiv::LimitSurface surface_;
};

glint::SceneDescription cubeScene(const std::string& extra) {
    return glint::test::loadScene(R"({"camera": {"type": "perspective"}, "shapes": [
        {"type": "subdiv", )" + std::string(kCubeJson) +
                                  extra + "}]}");
}

// Embree dices each face into rate x rate cells of (u, v) and splits each into two triangles
// whose corners x_i lie on the limit surface. A point of a triangle is sum b_i P(x_i), at the
// parameter x = sum b_i x_i; by Taylor about x, P(x_i) = P(x) + P'(x)(x_i - x) + R_i with
// |R_i| <= M |x_i - x|^2 / 2 (M: the cell's largest second derivative along a unit direction),
// and the first-order terms cancel since sum b_i (x_i - x) = 0. |x_i - x| is at most the cell's
// diagonal, sqrt(2) h: the triangle is within M h^2 of the surface at the same parameter.
double rateBound(const CubeLimit& limit, int face, double u, double v, double rate) {
    double h = 1 / rate;
    double u0 = std::floor(u * rate) * h, v0 = std::floor(v * rate) * h;
    return limit.maxSecondDerivative(face, u0, v0, h) * h * h;
}

TEST(Subdiv, EmbreeHitsLieOnOpenSubdivsLimitSurfaceWithinTheRateBound) {
    CubeLimit limit(false);
    for (double rate : {4.0, 16.0}) {
        glint::SceneDescription desc = cubeScene(R"(, "rate": )" + std::to_string(rate));
        glint::EmbreeScene accel(desc);
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> u(-0.5f, 0.5f);
        double worst = 0, worstOfBound = 0;
        int hits = 0;
        for (int k = 0; k < 4000; ++k) {
            Vec3f o = glint::test::randomUnit(rng) * 6.f;
            Vec3f target{u(rng), u(rng), u(rng)};
            glint::SurfaceHit hit;
            if (!accel.intersect({o, normalize(target - o)}, 1e30f, &hit)) continue;
            ++hits;
            CubeLimit::Eval e = limit.at(int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y));
            double d = length(Vec3d(hit.p) - e.p);
            double bound =
                rateBound(limit, int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y), rate);
            worst = std::max(worst, d);
            worstOfBound = std::max(worstOfBound, d / bound);
            ASSERT_LE(d, bound + length(Vec3d(hit.pError))) << "rate " << rate;
        }
        EXPECT_EQ(hits, 4000);
        std::printf(
            "[subdiv] rate %g: hits within %.3g of the limit surface, at most %.2f of "
            "their cell's bound\n",
            rate, worst, worstOfBound);
        // The bound is not vacuous: the tessellation's distance is of its order.
        EXPECT_GT(worstOfBound, 1.0 / 16) << "rate " << rate;
    }
}

// Straight down at (x, y) onto the top of the cube: the height of the hit.
float heightAt(const glint::EmbreeScene& accel, float x, float y) {
    glint::SurfaceHit hit;
    if (!accel.intersect({{x, y, 5}, {0, 0, -1}}, 1e30f, &hit)) return -1e30f;
    return hit.p.z;
}

TEST(Subdiv, SmoothCubeMovesInByWhatOpenSubdivSaysAndACreaseKeepsItsEdge) {
    // The face centre of the smooth cube: one Catmull-Clark step makes it a regular vertex
    // whose edge neighbours are at 3/4 and diagonal ones (the corners' new points) at 5/9; the
    // limit mask (16, 4, 1) / 36 of a valence-4 vertex puts it at 68/81.
    CubeLimit smooth(false), creased(true);
    EXPECT_NEAR(smooth.at(kTopFace, 0.5, 0.5).p.z, 68.0 / 81.0, 1e-12);
    EXPECT_NEAR(creased.at(kTopFace, 0.5, 0.5).p.z, 1.0, 1e-12);
    // Infinitely sharp edges and corners: the limit is the cube itself, up to its edges.
    for (double t : {0.0, 0.01, 0.5, 0.99, 1.0}) {
        CubeLimit::Eval e = creased.at(kTopFace, t, 0.5);
        EXPECT_NEAR(e.p.z, 1.0, 1e-12);
        EXPECT_NEAR(e.p.x, -1 + 2 * t, 1e-12);
    }
    for (const char* method :
         {R"(, "method": "embree", "rate": 16)", R"(, "method": "osd", "level": 4)"}) {
        glint::SceneDescription smoothDesc = cubeScene(method);
        glint::SceneDescription creasedDesc = cubeScene(method + std::string(kAllEdgesCreased));
        glint::EmbreeScene smoothAccel(smoothDesc), creasedAccel(creasedDesc);
        // At the face centre, a vertex of every tessellation and refinement: the limit point.
        // Float rounding of Embree's patch evaluation and of the hit is all that separates them.
        float centreError = 4 * glint::gamma(8);
        EXPECT_NEAR(heightAt(smoothAccel, 0, 0), 68.0 / 81.0, centreError) << method;
        EXPECT_NEAR(heightAt(creasedAccel, 0, 0), 1.0, centreError) << method;
        // 1 % of the way from the edge the creased cube is still flat; the smooth one has
        // rounded off by more than its centre moved in. Embree evaluates patches next to sharp
        // features by subdividing towards them a finite number of times, not exactly: its
        // creased face sags there by a few 1e-4 (measured 2.7e-4), a thousandth of the smooth
        // cube's 0.16.
        float featureError = 1e-3f;
        EXPECT_NEAR(heightAt(creasedAccel, 0.98f, 0), 1.0, featureError) << method;
        EXPECT_LT(heightAt(smoothAccel, 0.98f, 0), 68.0f / 81.0f) << method;
        glint::SurfaceHit side;
        ASSERT_TRUE(creasedAccel.intersect({{5, 0, 0.98f}, {-1, 0, 0}}, 1e30f, &side));
        EXPECT_NEAR(side.p.x, 1.0, featureError) << method;
    }
}

TEST(Subdiv, EdgeSegmentsFollowTheEdgesSizeOnScreen) {
    // A pinhole whose pixels are 1/128 wide at distance 1 (powers of two: exact in float).
    glint::accel::PixelFootprint f{{0, 0, 0}, {0, 1.f / 128}};
    // 1 long at distance 8: 16 pixels, 8 segments of 2 pixels; the same read from either end.
    EXPECT_EQ(glint::accel::edgeSegments({0, 0, -8}, {1, 0, -8}, f, 2), 8);
    EXPECT_EQ(glint::accel::edgeSegments({1, 0, -8}, {0, 0, -8}, f, 2), 8);
    // The nearest point of the edge decides: this one passes 8 from the eye at its middle.
    EXPECT_EQ(glint::accel::edgeSegments({-1, 0, -8}, {1, 0, -8}, f, 2), 16);
    // Rounded up, at least 1, at most Embree's 4096.
    EXPECT_EQ(glint::accel::edgeSegments({0, 0, -8}, {1, 0, -8}, f, 3), 6);
    EXPECT_EQ(glint::accel::edgeSegments({0, 0, -1024}, {1, 0, -1024}, f, 2), 1);
    EXPECT_EQ(glint::accel::edgeSegments({0, 0, 0}, {1, 0, 0}, f, 2), 4096);
    // An orthographic camera: every pixel 1/16 wide, however far.
    glint::accel::PixelFootprint ortho{{0, 0, 0}, {1.f / 16, 0}};
    EXPECT_EQ(glint::accel::edgeSegments({0, 0, -1024}, {1, 0, -1024}, ortho, 2), 8);
}

// Rays from inside a closed cage must all leave through its surface: a crack between faces
// diced at different rates would let some through. Near the camera and far from it, with one
// rate per edge from its size on screen.
TEST(Subdiv, ScreenSpaceRatesLeaveNoCracks) {
    for (const char* place : {R"([{"rotate": [30, 1, 1, 0]}, {"translate": [0.3, -0.2, -3]}])",
                              R"([{"rotate": [30, 1, 1, 0]}, {"translate": [0.3, -0.2, -40]}])"}) {
        glint::SceneDescription desc = glint::test::loadScene(
            R"({"render": {"resolution": [320, 240]}, "camera": {"type": "perspective"},
                "shapes": [{"type": "subdiv", )" +
            std::string(kCubeJson) + R"(, "pixels_per_segment": 3, "transform": )" + place + "}]}");
        glint::EmbreeScene accel(desc);
        Vec3f centre = desc.shapes[0].placements[0].renderFromObject.point(Vec3f{0, 0, 0});
        std::mt19937 rng(3);
        int escaped = 0;
        for (int k = 0; k < 20000; ++k) {
            glint::SurfaceHit hit;
            escaped += !accel.intersect({centre, glint::test::randomUnit(rng)}, 1e30f, &hit);
        }
        EXPECT_EQ(escaped, 0) << place;
    }
    // A camera that reports no pixel footprint cannot give one.
    EXPECT_NE(glint::test::errorOf([] {
                  glint::SceneDescription desc = cubeScene(R"(, "pixels_per_segment": 2)");
                  desc.camera.reset();
                  glint::EmbreeScene accel(desc);
              }),
              "no error");
}

// The start of issue 11's accuracy measurement: every camera ray of a small image that hits the
// cube, its hit's distance from OpenSubdiv's limit point at the same (u, v), in pixels of the
// image there (the camera's pixel cone at the hit's distance). A fixed rate's error shrinks on
// screen as the cube moves away. Dicing by pixels does not hold the error in pixels: a facet h
// long sags h^2 k / 8 from a surface of curvature k, so at h = s pixels of width w the sag is
// s^2 w k / 8 pixels, which grows with w, i.e. with distance; and it falls as s^2.
TEST(Subdiv, PositionErrorInPixelsFollowsPixelsPerSegment) {
    CubeLimit limit(false);
    struct Row {
        std::string rate;
        float distance;
        double meanPixels = 0, maxPixels = 0;
    };
    std::vector<Row> rows;
    for (const char* rate :
         {R"("rate": 8)", R"("pixels_per_segment": 8)", R"("pixels_per_segment": 2)"})
        for (float distance : {4.f, 16.f}) {
            std::string camera = R"({"type": "perspective", "position": [0.4, 0.9, )" +
                                 std::to_string(distance) + R"(], "look_at": [0, 0, 0]})";
            glint::SceneDescription desc = glint::test::loadScene(
                R"({"render": {"resolution": [96, 72]}, "camera": )" + camera +
                R"(, "shapes": [{"type": "subdiv", )" + kCubeJson + ", " + rate + "}]}");
            glint::EmbreeScene accel(desc);
            const glint::Camera& cam = *desc.camera;
            glint::RayCone cone = cam.pixelCone(96, 72);
            Row row{rate, distance};
            int hits = 0;
            for (int y = 0; y < 72; ++y)
                for (int x = 0; x < 96; ++x) {
                    glint::Ray ray = cam.generateRay({float(x) + 0.5f, float(y) + 0.5f}, 96, 72);
                    glint::SurfaceHit hit;
                    if (!accel.intersect(ray, 1e30f, &hit)) continue;
                    CubeLimit::Eval e =
                        limit.at(int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y));
                    double pixels = length(Vec3d(hit.p) - e.p) / double(cone.widthAt(hit.t));
                    row.meanPixels += pixels;
                    row.maxPixels = std::max(row.maxPixels, pixels);
                    ++hits;
                }
            ASSERT_GT(hits, 0);
            row.meanPixels /= hits;
            rows.push_back(row);
        }
    std::printf("[subdiv] position error against the limit surface, in pixels (96x72):\n");
    for (const Row& r : rows)
        std::printf("[subdiv]   %-26s at %4.0f: mean %.4f, max %.4f\n", r.rate.c_str(),
                    double(r.distance), r.meanPixels, r.maxPixels);
    EXPECT_GT(rows[0].maxPixels, 2 * rows[1].maxPixels);  // fixed rate: nearer is worse
    EXPECT_GT(rows[3].maxPixels, rows[2].maxPixels);      // by pixels: farther is worse
    EXPECT_LT(4 * rows[4].maxPixels, rows[2].maxPixels);  // 4x finer: many times better
    EXPECT_LT(4 * rows[5].maxPixels, rows[3].maxPixels);
}

// "method": "auto" keeps every pixel's hit within max_pixel_error pixels of the limit surface
// (its distance along the limit normal at the hit's (u, v), over the pixel's width there), near
// the camera and far from it, and takes fewer segments (less of Embree's memory) far away.
TEST(Subdiv, AutoRateKeepsThePixelErrorBelowItsTargetNearAndFar) {
    CubeLimit limit(false);
    constexpr int kWidth = 160, kHeight = 120;
    struct Row {
        float distance;
        double maxPixels = 0;
        int64_t bytes = 0;
    };
    std::vector<Row> rows;
    for (const char* target : {"0.5", "0.1"})
        for (float distance : {3.5f, 24.f}) {
            const std::string camera = R"({"type": "perspective", "position": [0.6, 1.1, )" +
                                       std::to_string(distance) + R"(], "look_at": [0, 0, 0]})";
            glint::SceneDescription desc = glint::test::loadScene(
                R"({"render": {"resolution": [160, 120]}, "camera": )" + camera +
                R"(, "shapes": [{"type": "subdiv", "method": "auto", "max_pixel_error": )" +
                target + ", " + kCubeJson + "}]}");
            glint::EmbreeScene accel(desc);
            const glint::Camera& cam = *desc.camera;
            const glint::RayCone cone = cam.pixelCone(kWidth, kHeight);
            Row row{distance, 0, accel.acceleratorBytes()};
            int hits = 0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x) {
                    glint::Ray ray =
                        cam.generateRay({float(x) + 0.5f, float(y) + 0.5f}, kWidth, kHeight);
                    glint::SurfaceHit hit;
                    if (!accel.intersect(ray, 1e30f, &hit)) continue;
                    const CubeLimit::Eval e =
                        limit.at(int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y));
                    const Vec3d n = normalize(cross(e.du, e.dv));
                    const double pixels =
                        std::abs(dot(Vec3d(hit.p) - e.p, n)) / double(cone.widthAt(hit.t));
                    row.maxPixels = std::max(row.maxPixels, pixels);
                    ++hits;
                }
            ASSERT_GT(hits, 100);
            std::printf(
                "[subdiv] auto, max_pixel_error %s, at %4.1f: at most %.3f px from the "
                "limit, %lld bytes of Embree's\n",
                target, double(distance), row.maxPixels, (long long)row.bytes);
            EXPECT_LT(row.maxPixels, std::stod(target)) << distance;
            // The model is not wasteful: the error is of the target's order.
            EXPECT_GT(row.maxPixels, std::stod(target) / 20) << distance;
            rows.push_back(row);
        }
    EXPECT_LT(rows[1].bytes, rows[0].bytes);  // far: cheaper
    EXPECT_LT(rows[3].bytes, rows[2].bytes);
    EXPECT_LT(rows[0].bytes, rows[2].bytes);  // a tighter target: dearer
}

// A cage with "instances" is built once and placed by Embree instances, each hit resolved in
// its placement: both methods, the Embree one against the limit surface through the inverse
// placement (a scale by 0.5 and a translation, so object-space distances halve).
TEST(Subdiv, InstancedCagesAreSharedAndResolvedInTheirPlacement) {
    CubeLimit limit(false);
    for (const char* method : {R"("method": "embree", "rate": 16)", R"("method": "osd")"}) {
        glint::SceneDescription desc = glint::test::loadScene(
            R"({"camera": {"type": "perspective"}, "shapes": [{"type": "subdiv", )" +
            std::string(kCubeJson) + ", " + method +
            R"(, "instances": [[{"translate": [-3, 0, 0]}], [{"scale": 0.5}, {"translate": [3, 0, 0]}]]}]})");
        glint::EmbreeScene accel(desc);
        EXPECT_EQ(accel.sharedMeshes(), 1) << method;
        EXPECT_EQ(accel.instances(), 2) << method;
        glint::SurfaceHit left, right;
        ASSERT_TRUE(accel.intersect({{-3, 0, 5}, {0, 0, -1}}, 1e30f, &left)) << method;
        ASSERT_TRUE(accel.intersect({{3, 0, 5}, {0, 0, -1}}, 1e30f, &right)) << method;
        // Face centres: vertices of every dicing, so the limit point up to rounding.
        float centreError = 4 * glint::gamma(8);
        EXPECT_NEAR(left.p.z, 68.0 / 81.0, centreError) << method;
        EXPECT_NEAR(right.p.z, 0.5 * 68.0 / 81.0, centreError) << method;
        // The limit normal there is +z by symmetry; the facet's leans by its curvature.
        EXPECT_NEAR(right.ns.z, 1, centreError) << method;
        EXPECT_GT(right.ng.z, 0) << method;
        if (std::string(method).find("embree") == std::string::npos) continue;
        // Off the centre, within the rate's bound of the limit surface, in object space.
        std::mt19937 rng(9);
        std::uniform_real_distribution<float> u(-0.2f, 0.2f);
        for (int k = 0; k < 200; ++k) {
            glint::SurfaceHit hit;
            ASSERT_TRUE(accel.intersect({{3 + u(rng), u(rng), 5}, {0, 0, -1}}, 1e30f, &hit));
            CubeLimit::Eval e = limit.at(int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y));
            Vec3d object = (Vec3d(hit.p) - Vec3d{3, 0, 0}) * 2.0;
            double bound =
                rateBound(limit, int(hit.primitiveId), double(hit.uv.x), double(hit.uv.y), 16);
            EXPECT_LE(length(object - e.p), bound + 2 * length(Vec3d(hit.pError)));
        }
    }
}

// The error of loading `shapeJson` (the shape on line 3 of the scene).
std::string shapeError(const std::string& shapeJson, const std::string& dir = ".") {
    return glint::test::errorOf([&] {
        glint::test::loadScene(
            "{\"camera\": {\"type\": \"perspective\"},\n \"shapes\": [\n" + shapeJson + "]}", dir);
    });
}

TEST(Subdiv, BadCagesAreErrorsAtFileAndLine) {
    const std::string cube8 =
        R"("positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]])";
    auto expect = [](const std::string& error, const std::string& where, const std::string& what) {
        EXPECT_NE(error.find(where), std::string::npos) << error;
        EXPECT_NE(error.find(what), std::string::npos) << error;
    };
    expect(shapeError(R"({"type": "subdiv", )" + cube8 + R"(, "indices": [0, 3, 2, 9]})"),
           "test-scene.json:3:", "uses vertex 9, out of range");
    expect(
        shapeError(R"({"type": "subdiv", )" + cube8 + R"(, "indices": [0, 1, 2, 3, 0, 1, 5, 4]})"),
        "test-scene.json:3:", "in the same direction");
    expect(shapeError(R"({"type": "subdiv", )" + cube8 +
                      R"(, "indices": [0, 1, 2, 3, 1, 0, 4, 5, 0, 1, 6, 7]})"),
           "test-scene.json:3:", "non-manifold");
    expect(shapeError(R"({"type": "subdiv", )" + std::string(kCubeJson) +
                      R"(, "creases": [0, 6], "crease_sharpness": [2]})"),
           "test-scene.json:4:", "crease 0 (0, 6) is not an edge");
    expect(shapeError(R"({"type": "subdiv", )" + std::string(kCubeJson) + R"(, "level": 2})"),
           "test-scene.json:4:", "applies to \"method\": \"osd\"");
    // The adaptive, auto and limit methods' parameters, each named where it is wrong.
    const std::pair<const char*, const char*> methodErrors[] = {
        {R"("method": "osd", "refinement": "sparse")", "must be \"uniform\" or \"adaptive\""},
        {R"("method": "osd", "patch_segments": 2)", "applies to \"refinement\": \"adaptive\""},
        {R"("method": "osd", "refinement": "adaptive", "patch_segments": 0)", "1 to 64"},
        {R"("max_pixel_error": 1)", "applies to \"method\": \"auto\""},
        {R"("method": "auto", "max_pixel_error": -1)", "a positive number of pixels"},
        {R"("method": "auto", "rate": 4)", "applies to \"method\": \"embree\""},
        {R"("method": "limit", "level": 4)", "applies to \"method\": \"osd\""},
        {R"("method": "limit", "uvs": [0,0, 1,0, 1,1, 0,1, 0,0, 1,0, 1,1, 0,1])",
         "uvs need \"method\": \"embree\" or \"osd\" with uniform refinement"},
        {R"("method": "nurbs")", "must be \"embree\", \"osd\", \"auto\" or \"limit\""},
    };
    for (const auto& [params, what] : methodErrors)
        expect(shapeError(R"({"type": "subdiv", )" + std::string(kCubeJson) + ", " + params + "}"),
               "test-scene.json:4:", what);

    // From an OBJ file: the error is at the file's line.
    std::string dir = glint::test::makeTempDir();
    glint::test::writeFile(dir + "/nan.obj", "v 0 0 0\nv 1 0 0\nv 1 nan 0\nf 1 2 3\n");
    expect(shapeError(R"({"type": "subdiv", "file": "nan.obj"})", dir), "nan.obj:3:", "not finite");
    glint::test::writeFile(dir + "/fan.obj",
                           "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                           "f 1 2 3\nf 2 1 4\nf 1 2 5\n");
    expect(shapeError(R"({"type": "subdiv", "file": "fan.obj"})", dir),
           "fan.obj:8:", "non-manifold");
    glint::test::writeFile(dir + "/range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
    expect(shapeError(R"({"type": "subdiv", "file": "range.obj"})", dir),
           "range.obj:4:", "out of range");
    std::filesystem::remove_all(dir);
}

}  // namespace
