// SPDX-License-Identifier: Apache-2.0
// The subdiv shape's "auto" method: the edge levels it gives Embree cover a non-quad face's
// inner edges, its cost model counts what Embree builds, and the way it takes (Embree's native
// surface or OpenSubdiv's uniform refinement) is the cheaper one and stays within its pixel
// error against the "limit" method's render of the same rays.
#include "subdiv_cages.h"
#include "test_support.h"

#include "accel/embree_scene.h"
#include "accel/subdivision_choice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace {

using glint::Vec3f;

constexpr int kWidth = 160, kHeight = 120;

using glint::test::domeCage;
using glint::test::kPentagonalPrism;

glint::SceneDescription sceneOf(const std::string& cage, const std::string& method,
                                const std::string& position) {
    return glint::test::loadScene(
        R"({"render": {"resolution": [160, 120], "render_space": "world"},
            "camera": {"type": "perspective", "position": )" +
        position + R"(, "look_at": [0, 0, 0], "fov": 30},
            "shapes": [{"type": "subdiv", )" +
        method + ", " + cage + "}]}");
}

// The largest distance, in pixels along the limit normal, between the hits of `desc` and of the
// same cage's "limit" method on every camera ray (tools/chart-subdiv's measure: rays that see
// surfaces facing more than 30 degrees apart are across a silhouette or crease, not an error).
double maxPixelError(const glint::SceneDescription& desc, const glint::SceneDescription& limit) {
    glint::EmbreeScene accel(desc), reference(limit);
    const glint::Camera& cam = *desc.camera;
    const glint::RayCone cone = cam.pixelCone(kWidth, kHeight);
    const float sameSurface = std::cos(30.f * 3.14159265f / 180.f);
    double worst = 0;
    int compared = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const glint::Ray ray =
                cam.generateRay({float(x) + 0.5f, float(y) + 0.5f}, kWidth, kHeight);
            glint::SurfaceHit a, b;
            if (!accel.intersect(ray, 1e30f, &a) || !reference.intersect(ray, 1e30f, &b)) continue;
            if (dot(a.ng, b.ng) < sameSurface) continue;
            ++compared;
            worst = std::max(
                worst, std::abs(dot(glint::Vec3d(a.p) - glint::Vec3d(b.p), glint::Vec3d(b.ng))) /
                           double(cone.widthAt(b.t)));
        }
    // Far away the chart's cages cover some 100 pixels.
    EXPECT_GT(compared, 50);
    return worst;
}

glint::accel::SubdivisionChoice choiceOf(const glint::SceneDescription& desc,
                                         int64_t* bytes = nullptr) {
    glint::EmbreeScene accel(desc);
    if (bytes) *bytes = accel.acceleratorBytes();
    EXPECT_EQ(accel.subdivisionChoices().size(), 1u);
    return accel.subdivisionChoices().empty() ? glint::accel::SubdivisionChoice{}
                                              : accel.subdivisionChoices()[0];
}

// Embree dices a pentagon as five quads whose inner edges take half the level of the cage edge
// they start from: each edge's level is at least twice the inner edge's need, and on quads it
// is the edge's own need.
TEST(SubdivAuto, EdgeLevelsCoverANonQuadFacesInnerEdges) {
    glint::SubdivisionCage cage;
    // A regular pentagon of side 1.18 (its inner edges 0.81 long, 1.37 times half a side) and a
    // unit quad beside it.
    for (int k = 0; k < 5; ++k)
        cage.positions.push_back(
            {std::cos(2 * 3.14159265f * k / 5), std::sin(2 * 3.14159265f * k / 5), 0});
    cage.positions.push_back({2, 0, 0});
    cage.positions.push_back({2, 1, 0});
    cage.faceSizes = {5, 4};
    cage.indices = {0, 1, 2, 3, 4, 0, 5, 6, 1};
    cage.maxPixelError = 0.5f;
    cage.edgeCurvature.assign(cage.indices.size(), 2.f);
    const glint::accel::PixelFootprint footprint{{0, 0, 10}, {0, 0.002f}};
    const glint::Transform identity;
    const std::vector<float> levels =
        glint::accel::cageEdgeLevels(cage, cage.indices.data(), std::span(&identity, 1), footprint);
    ASSERT_EQ(levels.size(), cage.indices.size());
    Vec3f centre;
    for (int k = 0; k < 5; ++k) centre += cage.positions[size_t(k)] * 0.2f;
    for (size_t k = 1; k < 5; ++k) {  // the pentagon's edges not shared with the quad
        const Vec3f a = cage.positions[k], b = cage.positions[(k + 1) % 5];
        const float outer = glint::accel::autoEdgeSegments(a, b, 2.f, footprint, 0.5f);
        const float inner =
            glint::accel::autoEdgeSegments((a + b) * 0.5f, centre, 2.f, footprint, 0.5f);
        EXPECT_EQ(levels[k], std::max(outer, 2 * inner)) << k;
        EXPECT_GT(2 * inner, outer) << k;  // here the inner edges decide
    }
    // The shared edge: the pentagon's inner edge decides on both faces.
    EXPECT_EQ(levels[0], levels[5 + 3]);
    const float quadOnly =
        glint::accel::autoEdgeSegments(cage.positions[5], cage.positions[6], 2.f, footprint, 0.5f);
    EXPECT_EQ(levels[5 + 1], quadOnly);
}

// The cost model against the grids it describes: a quad's grid has max(opposite levels) + 1
// points a side, a pentagon's five patches half its edges' levels.
TEST(SubdivAuto, CostModelCountsEmbreesGridsAndOpenSubdivsTriangles) {
    glint::SubdivisionCage cage;
    cage.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0.5f, 0}};
    cage.faceSizes = {4, 5};
    cage.indices = {0, 1, 2, 3, 0, 3, 2, 1, 4};
    // Per face corner; the quad's 4, 6, 4, 2 make a 7 x 5 grid.
    const std::vector<float> levels = {4, 6, 4, 2, 2, 4, 6, 3, 8};
    const glint::accel::SubdivisionCost cost = glint::accel::subdivisionCost(cage, levels, 5);
    // The pentagon's edge levels 2, 4, 6, 3, 8 halve to 1, 2, 3, 2 (1.5 up), 4; patch i has
    // max(here, before) + 1 points a side.
    const double half[5] = {1, 2, 3, 2, 4};
    double pentagonPoints = 0;
    for (int i = 0; i < 5; ++i) {
        const double side = std::max(half[i], half[(i + 4) % 5]) + 1;
        pentagonPoints += side * side;
    }
    EXPECT_DOUBLE_EQ(cost.nativeBytes, 32 * (7 * 5 + pentagonPoints) + 188 * 6);
    // The finest edge, 8, needs level 3: 4 + 5 quads at level 1, 64 each at level 3.
    EXPECT_EQ(cost.level, 3);
    EXPECT_EQ(cost.refinedTriangles, 2u * 9 * 16);
    EXPECT_EQ(cost.minLevel, 2.f);
    EXPECT_EQ(cost.maxLevel, 8.f);
    // Past the deepest level offered, there is no refinement to take.
    EXPECT_EQ(glint::accel::subdivisionCost(cage, levels, 2).level, 0);
}

// On the chart's pentagonal prism, near and far: within the target (the model without the
// inner edges was 0.524 px off near for 0.5), Embree's surface (cheaper there), and not
// needlessly fine.
TEST(SubdivAuto, KeepsThePentagonalPrismWithinItsTargetNearAndFar) {
    for (const char* position : {"[0.8, 1.4, 4]", "[0.8, 1.4, 24]"}) {
        const glint::SceneDescription autoScene =
            sceneOf(kPentagonalPrism, R"("method": "auto")", position);
        const glint::SceneDescription limit =
            sceneOf(kPentagonalPrism, R"("method": "limit")", position);
        const double error = maxPixelError(autoScene, limit);
        std::printf("[subdiv] auto on the pentagonal prism at %s: %.3f px\n", position, error);
        EXPECT_LT(error, 0.5) << position;
        EXPECT_GT(error, 0.5 / 20) << position;
        const glint::accel::SubdivisionChoice choice = choiceOf(autoScene);
        EXPECT_FALSE(choice.refined) << position;
        EXPECT_LT(choice.cost.nativeBytes, choice.cost.refinedBytes) << position;
    }
}

// A triangle cage far away, where uniform level 1 already meets the target, takes OpenSubdiv's
// triangles, which Embree holds in less memory than its own surface at the same rate; near the
// camera it takes Embree's surface. Both stay within the target.
TEST(SubdivAuto, TakesOpenSubdivWhereItIsCheaperAndEmbreeWhereThatIs) {
    const std::string cage = domeCage();
    struct Case {
        const char* position;
        bool refined;
    };
    for (const Case& c : {Case{"[0.5, 1, 16]", true}, Case{"[0.5, 1, 3]", false}}) {
        const glint::SceneDescription autoScene = sceneOf(cage, R"("method": "auto")", c.position);
        int64_t autoBytes = 0;
        const glint::accel::SubdivisionChoice choice = choiceOf(autoScene, &autoBytes);
        EXPECT_EQ(choice.refined, c.refined) << c.position;
        std::printf("[subdiv] dome at %s: %s\n", c.position,
                    glint::accel::describe(choice).c_str());
        // What the two ways measure, built as the fixed methods: uniform at the level auto
        // names, Embree at the finest of auto's edge levels (where auto's levels are all one).
        int64_t osdBytes = 0, embreeBytes = 0;
        {
            glint::EmbreeScene osd(
                sceneOf(cage, R"("method": "osd", "level": )" + std::to_string(choice.cost.level),
                        c.position));
            osdBytes = osd.acceleratorBytes();
            glint::EmbreeScene embree(sceneOf(
                cage, R"("method": "embree", "rate": )" + std::to_string(choice.cost.maxLevel),
                c.position));
            embreeBytes = embree.acceleratorBytes();
        }
        if (c.refined) {
            EXPECT_EQ(choice.cost.level, 1) << c.position;
            EXPECT_EQ(autoBytes, osdBytes) << c.position;  // built as those triangles
            EXPECT_LT(osdBytes, embreeBytes) << c.position;
        } else {
            EXPECT_LT(autoBytes, osdBytes) << c.position;
        }
        const double error =
            maxPixelError(autoScene, sceneOf(cage, R"("method": "limit")", c.position));
        std::printf("[subdiv] dome at %s: %.3f px from the limit\n", c.position, error);
        EXPECT_LT(error, 0.5) << c.position;
    }
}

}  // namespace
