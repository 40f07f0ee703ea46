// SPDX-License-Identifier: Apache-2.0
// The render loop's promise that an image depends on (seed, pixel) alone: bit-identical for any
// number of threads and any tile size. A "two-thread" render proves nothing when the second TBB
// worker never got a tile (common on a loaded two-core machine), so the thread test checks
// RenderResult::tileThreads, retries a bounded number of times, and skips loudly rather than
// pass on a one-thread comparison.
#include "test_support.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <bit>
#include <cstdint>
#include <cstring>

namespace {

// A floor filling the frame under a point light, with a glass and a mirror sphere on it: every
// pixel's value changes with its jittered sample positions, so a pixel given another random
// sequence almost surely comes out different. Many small tiles with real work in each (8
// jittered samples per pixel, reflection and refraction) give the second worker time to join.
std::string busyScene(int tileSize, int threads, const std::string& integrator = "whitted") {
    return R"({
      "integrator": {"type": ")" +
           integrator + R"("},
      "render": {"resolution": [96, 72], "spp": 8, "filter": "gaussian", "seed": 7,
                 "tile_size": )" +
           std::to_string(tileSize) + R"(, "threads": )" + std::to_string(threads) + R"(},
      "camera": {"type": "perspective", "position": [0, 3, 4], "look_at": [0, 0, 0], "fov": 40},
      "materials": [
        {"name": "glass", "type": "classic", "transmission": 0.9, "ior": 1.5, "fresnel": true},
        {"name": "mirror", "type": "classic", "reflection": 0.7, "phong": 0.5},
        {"name": "floor", "type": "classic", "pigment": [0.8, 0.7, 0.5]}],
      "lights": [{"type": "point", "position": [3, 5, 4]}],
      "shapes": [
        {"type": "sphere", "material": "glass", "center": [-0.7, 0.6, 0], "radius": 0.6},
        {"type": "sphere", "material": "mirror", "center": [0.7, 0.6, 0], "radius": 0.6},
        {"type": "plane", "material": "floor"}]
    })";
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Pixels whose colour differs, for a failure message that says how much broke.
int differingPixels(const glint::Image& a, const glint::Image& b) {
    int n = 0;
    for (size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4)
        n += std::bit_cast<uint32_t>(a.rgba[i]) != std::bit_cast<uint32_t>(b.rgba[i]) ||
             std::bit_cast<uint32_t>(a.rgba[i + 1]) != std::bit_cast<uint32_t>(b.rgba[i + 1]) ||
             std::bit_cast<uint32_t>(a.rgba[i + 2]) != std::bit_cast<uint32_t>(b.rgba[i + 2]);
    return n;
}

void expectIdentical(const glint::RenderResult& reference, const glint::RenderResult& other,
                     const std::string& what) {
    EXPECT_TRUE(sameBits(reference.image.rgba, other.image.rgba))
        << what << ": " << differingPixels(reference.image, other.image) << " of "
        << reference.image.width * reference.image.height << " pixels differ";
    EXPECT_TRUE(sameBits(reference.image.albedo, other.image.albedo)) << what;
    EXPECT_TRUE(sameBits(reference.image.normal, other.image.normal)) << what;
    EXPECT_TRUE(sameBits(reference.image.depth, other.image.depth)) << what;
    EXPECT_EQ(reference.stats.total(), other.stats.total()) << what;
}

TEST(Determinism, ARenderOnOneThreadUsesOneThread) {
    glint::RenderResult one = glint::test::render(glint::test::loadScene(busyScene(4, 1)));
    EXPECT_EQ(one.tileThreads, 1);
}

// A render on at most two threads, made two ways in turn: through the scene's "threads": 2, for
// which renderImage makes a task_arena of its own, and through "threads": 0 (the caller's arena)
// with TBB capped at two threads. The second is there because TBB (2021.8, on a loaded machine)
// often gives a freshly made arena no worker for many renders in a row, while the process's
// default arena keeps its worker.
glint::RenderResult renderOnTwoThreads(int attempt, const std::string& integrator) {
    if (attempt % 2 == 0)
        return glint::test::render(glint::test::loadScene(busyScene(4, 2, integrator)));
    tbb::global_control cap(tbb::global_control::max_allowed_parallelism, 2);
    return glint::test::render(glint::test::loadScene(busyScene(4, 0, integrator)));
}

// Whitted draws random numbers only for pixel jitter; the path tracer draws them at every
// vertex as well, so it is checked on its own.
class TwoThreads : public ::testing::TestWithParam<const char*> {};

TEST_P(TwoThreads, ThatBothRenderedTilesGiveTheOneThreadImage) {
    const std::string integrator = GetParam();
    glint::RenderResult one =
        glint::test::render(glint::test::loadScene(busyScene(4, 1, integrator)));
    ASSERT_EQ(one.tileThreads, 1);
    // Each render takes a fraction of a second; a second thread that misses all of them means
    // the machine gives this process one core, where no two-thread claim can be checked.
    constexpr int kAttempts = 20;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        glint::RenderResult two = renderOnTwoThreads(attempt, integrator);
        ASSERT_GE(two.tileThreads, 1);
        ASSERT_LE(two.tileThreads, 2);
        // A render where only one thread took tiles must match too; it just proves less.
        expectIdentical(one, two,
                        "attempt " + std::to_string(attempt + 1) + " with " +
                            std::to_string(two.tileThreads) + " thread(s) rendering tiles");
        if (two.tileThreads == 2) return;
    }
    GTEST_SKIP() << "\n*** NOT TESTED (" << integrator << "): in " << kAttempts
                 << " two-thread renders the second thread never rendered a tile (the machine is "
                    "too busy or has one core). 1-vs-2-thread determinism is UNVERIFIED. ***";
}

INSTANTIATE_TEST_SUITE_P(Determinism, TwoThreads, ::testing::Values("whitted", "path"));

TEST(Determinism, TileSizeDoesNotChangeTheImage) {
    // Pixel seeds must not depend on which tile a pixel is in, nor on how many tiles came before,
    // and the Gaussian's splats must be summed in one order whatever the tiles (1 and 7 round up
    // to its 16-pixel blocks, 40 to 48, which splits the image into tiles of another shape).
    glint::RenderResult reference = glint::test::render(glint::test::loadScene(busyScene(16, 0)));
    for (int tileSize : {1, 7, 40, 64}) {
        glint::RenderResult r = glint::test::render(glint::test::loadScene(busyScene(tileSize, 0)));
        expectIdentical(reference, r, "tile_size " + std::to_string(tileSize) + " against 16");
    }
}

TEST(Determinism, TheSeedChangesTheJitteredImage) {
    // Without this the tests above would also pass for a loop that ignored its random numbers.
    glint::RenderResult seven = glint::test::render(glint::test::loadScene(busyScene(16, 0)));
    glint::SceneDescription reseeded = glint::test::loadScene(busyScene(16, 0));
    reseeded.render.seed = 8;
    glint::RenderResult eight = glint::test::render(reseeded);
    // Nearly every pixel: only those whose samples all see one flat colour can agree.
    int total = seven.image.width * seven.image.height;
    EXPECT_GT(differingPixels(seven.image, eight.image), total * 9 / 10);
}

}  // namespace
