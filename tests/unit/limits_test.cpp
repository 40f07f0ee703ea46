// SPDX-License-Identifier: Apache-2.0
// The memory budget (--max-memory, glint/memory.h): image buffers estimated from the resolution
// and refused before they are allocated, the texture cache's share of the budget, and the sizes
// a scene declares (JSON values, OBJ files, glTF accessors, POV-Ray arrays, subdivision levels)
// refused at the line or key that declared them.
#include "gltf_writer.h"
#include "host/imageio.h"
#include "render/checkpoint.h"
#include "render/image_memory.h"
#include "scene/json.h"
#include "test_support.h"

#include <glint/memory.h>

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using glint::test::errorOf;
using glint::test::readFile;
using glint::test::runGlint;
using glint::test::writeFile;

constexpr uint64_t kMiB = uint64_t(1) << 20;

/// Sets the process's budget for one test and restores the default after it.
struct BudgetScope {
    explicit BudgetScope(uint64_t bytes) { glint::setMemoryBudget(bytes); }
    ~BudgetScope() { glint::setMemoryBudget(0); }
    BudgetScope(const BudgetScope&) = delete;
    BudgetScope& operator=(const BudgetScope&) = delete;
};

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

const char* kSmallScene = R"({
  "render": {"resolution": [32, 24], "spp": 4, "seed": 5},
  "camera": {"type": "perspective", "position": [0, 1, 4], "look_at": [0, 0.5, 0], "fov": 40},
  "lights": [{"type": "point", "position": [3, 5, 4]}],
  "shapes": [{"type": "sphere", "center": [0, 0.6, 0], "radius": 0.6}, {"type": "plane"}]
})";

class Limits : public ::testing::Test {
  protected:
    void SetUp() override { dir_ = glint::test::makeTempDir(); }
    void TearDown() override { fs::remove_all(dir_); }
    std::string dir_;
};

// ---- Image buffers ----------------------------------------------------------------------------

TEST(ImageMemory, EstimatesEachBufferFromTheResolution) {
    glint::RenderSettings s;
    s.width = 64, s.height = 32, s.spp = 4, s.tileSize = 16;
    s.filter = glint::PixelFilter::Box;
    const glint::ImageMemory m =
        glint::estimateImageMemory(glint::imageJobFor(s, std::nullopt, std::nullopt, 2));
    // 2048 pixels: each block's total has 5 splatted and 10 own floats per pixel (no margin).
    EXPECT_EQ(m.blockCount, 8u);
    EXPECT_EQ(m.blocks, 8 * sizeof(glint::BlockRecord));
    EXPECT_EQ(m.state, 2048u * 15 * 4);
    EXPECT_EQ(m.film, 2048u * 15 * 4);
    EXPECT_EQ(m.image, 2048u * 12 * 4);
    EXPECT_EQ(m.output, 2 * m.image);  // the EXR's floats and its encoded bytes
    // Two workers, each with a 16x16 block's leaf and the three nodes of 4 samples.
    EXPECT_EQ(m.inFlight, 2u * 4 * (256 * 15 * 4));
    EXPECT_EQ(m.peak(), m.blocks + m.state + m.image + m.output);

    // Samples 1:4 leave two nodes per block ([1, 2) and [2, 4)); a crop holds only its blocks.
    const glint::ImageMemory range = glint::estimateImageMemory(
        glint::imageJobFor(s, std::nullopt, std::pair<uint32_t, uint32_t>(1, 4), 2));
    EXPECT_EQ(range.state, 2 * m.state);
    const glint::ImageMemory crop = glint::estimateImageMemory(
        glint::imageJobFor(s, glint::PixelWindow{16, 0, 32, 16}, std::nullopt, 2));
    EXPECT_EQ(crop.state, 256u * 15 * 4);
    EXPECT_EQ(crop.image, 256u * 12 * 4);
    EXPECT_EQ(crop.film, m.film);  // the film is assembled for the whole frame
}

TEST(ImageMemory, GaussianBlocksHoldTheirMargin) {
    glint::RenderSettings s;
    s.width = 16, s.height = 16, s.spp = 1;
    s.filter = glint::PixelFilter::Gaussian;
    const glint::ImageJob job = glint::imageJobFor(s, std::nullopt, std::nullopt, 1);
    const uint64_t side = 16 + 2 * uint64_t(job.grid.margin);
    ASSERT_GT(job.grid.margin, 0);
    EXPECT_EQ(glint::estimateImageMemory(job).state, (side * side * 5 + 256 * 10) * 4);
}

TEST(ImageMemory, ATooLargeFrameIsRefusedBeforeRendering) {
    BudgetScope budget(16 * kMiB);
    glint::SceneDescription scene = glint::test::loadScene(kSmallScene);
    scene.render.width = scene.render.height = 1024;
    const std::string e = errorOf([&] { glint::test::render(scene); });
    EXPECT_TRUE(contains(e, "a 1024x1024 render's image buffers")) << e;
    EXPECT_TRUE(contains(e, "more than the memory limit of 16 MiB (--max-memory)")) << e;
    EXPECT_TRUE(contains(e, "raise it with --max-memory SIZE")) << e;
}

TEST(ImageMemory, ARenderThatFitsRendersAsWithoutALimit) {
    const glint::SceneDescription scene = glint::test::loadScene(kSmallScene);
    const glint::RenderResult free = glint::test::render(scene);
    glint::RenderResult bounded;
    {
        BudgetScope budget(4 * kMiB);
        bounded = glint::test::render(scene);
    }
    ASSERT_EQ(free.image.rgba.size(), size_t(32 * 24 * 4));
    EXPECT_EQ(free.image.rgba, bounded.image.rgba);
    EXPECT_EQ(free.image.albedo, bounded.image.albedo);
}

TEST(ImageMemory, TheTextureCacheGetsAQuarterOfTheBudget) {
    // Loads OpenImageIO, as an image texture would: the bound applies to a loaded cache.
    glint::imageio::probe("/nonexistent.exr");
    const glint::SceneDescription scene = glint::test::loadScene(kSmallScene);
    {
        BudgetScope budget(64 * kMiB);
        glint::test::render(scene);
        EXPECT_EQ(glint::imageio::textureCacheBound(), 16.f);
    }
    {
        // A quarter of 64 GiB is more than the scene's texture_cache_mb (1024), which holds.
        BudgetScope budget(64 * 1024 * kMiB);
        glint::test::render(scene);
        EXPECT_EQ(glint::imageio::textureCacheBound(), 1024.f);
    }
}

TEST_F(Limits, CommandLineRefusesAFrameWithoutTouchingTheOutput) {
    const std::string scene = dir_ + "/scene.json", existing = dir_ + "/existing.png";
    writeFile(scene, kSmallScene);
    writeFile(existing, "precious bytes that must survive");
    glint::test::CommandResult r = runGlint("render " + scene + " -o " + existing +
                                            " --quiet --resolution 1024x1024 --max-memory 64M");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output.rfind(scene + ": error: a 1024x1024 render's image buffers", 0), 0u)
        << r.output;
    EXPECT_TRUE(contains(r.output, "more than the memory limit of 64 MiB (--max-memory)"))
        << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_EQ(readFile(existing), "precious bytes that must survive");

    const std::string fresh = dir_ + "/fresh.exr";
    r = runGlint("render " + scene + " -o " + fresh + " --quiet --resolution 1024x1024 " +
                 "--max-memory 64M --checkpoint " + dir_ + "/state");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_FALSE(fs::exists(dir_ + "/state"));
    // The frame fits a bigger budget.
    r = runGlint("render " + scene + " -o " + fresh + " --quiet --resolution 64x64 " +
                 "--max-memory 64M");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(fresh));
}

TEST_F(Limits, MergeRefusesAFrameBeyondTheBudget) {
    const std::string scene = dir_ + "/scene.json", part = dir_ + "/part.state";
    writeFile(scene, kSmallScene);
    glint::test::CommandResult r = runGlint("render " + scene + " --quiet --resolution 128x128 " +
                                            "--spp 1 --checkpoint " + part);
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string merged = dir_ + "/merged.exr";
    r = runGlint("merge " + part + " -o " + merged + " --quiet --max-memory 1M");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output.rfind(part + ": error: a 128x128 render's image buffers", 0), 0u)
        << r.output;
    EXPECT_FALSE(fs::exists(merged));
    r = runGlint("merge " + part + " -o " + merged + " --quiet --max-memory 64M");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(merged));
}

TEST_F(Limits, CommandLineReadsSizes) {
    const std::string scene = dir_ + "/scene.json";
    writeFile(scene, kSmallScene);
    for (const char* bad : {"12X", "0.5K", "4GG", "-1G", "G"}) {
        glint::test::CommandResult r =
            runGlint("render " + scene + " -o " + dir_ + "/a.png --max-memory " + bad);
        EXPECT_EQ(r.status, 2) << bad << ": " << r.output;
        EXPECT_TRUE(contains(r.output, "--max-memory needs a size such as 4G or 512M")) << r.output;
    }
    // Fractions, units and bytes all read as the same limit.
    for (const char* same : {"0.015625G", "16M", "16MiB", "16384K", "16777216"}) {
        glint::test::CommandResult r =
            runGlint("render " + scene + " -o " + dir_ +
                     "/a.png --resolution 1024x1024 --max-memory " + same);
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_TRUE(contains(r.output, "memory limit of 16 MiB (--max-memory)")) << r.output;
    }
}

// ---- Sizes a scene declares -------------------------------------------------------------------

TEST_F(Limits, JsonValuesPastTheBudgetAreRefusedWhereTheyAre) {
    // Line 3 holds a mesh of 30000 inline numbers: some hundred bytes each as parsed values.
    std::ostringstream scene;
    scene << "{\"camera\": {\"type\": \"perspective\"},\n \"shapes\": [{\"type\": \"mesh\",\n"
          << "  \"positions\": [";
    for (int i = 0; i < 30000; ++i) scene << (i ? ", " : "") << i % 7;
    scene << "],\n  \"indices\": [0, 1, 2]}]}\n";
    const std::string path = dir_ + "/scene.json";
    writeFile(path, scene.str());
    glint::test::host();  // its plugins discovered before the budget is lowered
    BudgetScope budget(2 * kMiB);
    const std::string e =
        errorOf([&] { glint::loadScene(path, glint::test::host(), glint::SceneOverrides{}); });
    EXPECT_EQ(e.rfind(path + ":3:", 0), 0u) << e;
    EXPECT_TRUE(contains(e, "the document's values up to here")) << e;
    EXPECT_TRUE(contains(e, "more than the memory limit of 2 MiB (--max-memory)")) << e;
}

TEST_F(Limits, ObjFilePastTheBudgetIsRefusedAtItsLine) {
    std::ofstream obj(dir_ + "/mesh.obj");
    for (int i = 0; i < 20000; ++i) obj << "v " << i << " 0 0\n";
    obj << "f 1 2 3\n";
    obj.close();
    glint::test::host();
    BudgetScope budget(256 * 1024);
    const std::string e = errorOf([&] {
        glint::test::loadScene(
            R"({"camera": {"type": "perspective"}, "shapes": [{"type": "mesh", "file": "mesh.obj"}]})",
            dir_);
    });
    // Each vertex is priced at twice its 12 bytes: 10923 of them pass 256 KiB, on line 10924.
    EXPECT_EQ(e.rfind(dir_ + "/mesh.obj:10924:1: error: mesh file", 0), 0u) << e;
    EXPECT_TRUE(contains(e, "more than the memory limit of 256 KiB (--max-memory)")) << e;
}

TEST_F(Limits, GltfAccessorPastTheBudgetIsRefusedAtItsCount) {
    // 50000 float positions: 600 KB in the file, 1.2 MB decoded to doubles.
    glint::test::GltfWriter w = glint::test::GltfWriter::triangle();
    std::vector<float> positions(3 * 50000, 0.f);
    for (size_t i = 0; i < positions.size(); ++i) positions[i] = float(i % 3 == 1);
    w.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = w.positions(positions);
    w.json["meshes"][0]["primitives"][0].erase("indices");
    const std::string file = dir_ + "/big.gltf", existing = dir_ + "/existing.png";
    w.writeGltf(file);
    writeFile(existing, "precious bytes that must survive");
    glint::test::CommandResult r =
        runGlint("render " + file + " -o " + existing + " --quiet --max-memory 1M");
    EXPECT_EQ(r.status, 2) << r.output;
    const std::string accessor = std::to_string(w.json["accessors"].size() - 1);
    EXPECT_EQ(r.output.rfind(file + ": error: accessor " + accessor + " (50000 VEC3 elements", 0),
              0u)
        << r.output;
    EXPECT_TRUE(contains(r.output, "more than the memory limit of 1 MiB (--max-memory)"))
        << r.output;
    EXPECT_TRUE(contains(r.output, " at /accessors/" + accessor + "/count\n")) << r.output;
    EXPECT_EQ(readFile(existing), "precious bytes that must survive");
}

TEST_F(Limits, PovArrayPastTheBudgetIsRefusedAtItsDeclaration) {
    writeFile(dir_ + "/scene.pov", "#declare Big = array[1000000];\nsphere { 0, 1 }\n");
    glint::test::host();
    BudgetScope budget(16 * kMiB);
    const std::string e = errorOf([&] {
        glint::loadScene(dir_ + "/scene.pov", glint::test::host(), glint::SceneOverrides{});
    });
    EXPECT_EQ(e.rfind(dir_ + "/scene.pov:1:", 0), 0u) << e;
    EXPECT_TRUE(contains(e, "an array of 1000000 elements needs")) << e;
    EXPECT_TRUE(contains(e, "(--max-memory)")) << e;
}

TEST(SubdivLimits, ARefinementPastTheBudgetIsRefusedAtItsLevel) {
    const std::string cube = R"("method": "osd",
        "positions": [-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1,
                      -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1],
        "indices": [0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 3, 7, 6, 2, 0, 4, 7, 3, 1, 2, 6, 5])";
    glint::test::host();
    BudgetScope budget(64 * kMiB);
    // Level 8 makes 65536 quads of each of the 6 faces, some 300 bytes each.
    const std::string e = errorOf([&] {
        glint::test::createObject(glint::Kind::Shape, "subdiv", "{" + cube + R"(, "level": 8})");
    });
    EXPECT_TRUE(contains(e, "level 8 of a 6-face cage (393216 quads) needs")) << e;
    EXPECT_TRUE(contains(e, "more than the memory limit of 64 MiB (--max-memory)")) << e;
    // Level 3 (384 quads) fits.
    EXPECT_EQ(errorOf([&] {
                  glint::test::createObject(glint::Kind::Shape, "subdiv",
                                            "{" + cube + R"(, "level": 3})");
              }),
              "no error");
}

// A state whose block count its file cannot hold: the count is the body's last field when the
// state has no blocks, patched here and the checksum made to match, as a hostile file would.
std::vector<unsigned char> stateClaimingBlocks(int side, int block) {
    glint::RenderState st;
    st.grid = {side, side, block, 0};
    st.spp = st.sampleEnd = 1;
    st.window = {0, 0, side, side};
    std::vector<unsigned char> bytes = glint::encodeState(st);
    const size_t body = bytes.size() - 8 - 8;  // the checksum and the end marker follow it
    const uint64_t count = uint64_t(side / block) * uint64_t(side / block);
    std::memcpy(&bytes[body - 8], &count, 8);
    const uint64_t hash =
        glint::fnv1a(std::string_view(reinterpret_cast<const char*>(bytes.data()), body));
    std::memcpy(&bytes[body], &hash, 8);
    return bytes;
}

TEST(CheckpointLimits, ABlockCountTheFileCannotHoldIsRefusedBeforeAllocation) {
    // 4 million one-pixel blocks, some 500 MB of records, in a file of a hundred bytes.
    const std::string e = errorOf([] { glint::decodeState(stateClaimingBlocks(2048, 1), "s"); });
    EXPECT_TRUE(contains(e, "it ends inside its blocks")) << e;
    // 2^32 blocks: more than the render loop's int indices count.
    const std::string big = errorOf([] { glint::decodeState(stateClaimingBlocks(65536, 1), "s"); });
    EXPECT_TRUE(contains(big, "its frame has 4294967296 blocks, more than an int counts")) << big;
}

TEST(MemoryBudget, FormatsAndDefaults) {
    EXPECT_EQ(glint::formatBytes(512), "512 bytes");
    EXPECT_EQ(glint::formatBytes(512 * kMiB), "512 MiB");
    EXPECT_EQ(glint::formatBytes(3 * kMiB / 2 * 1024), "1.5 GiB");
    EXPECT_EQ(glint::memoryBudget(), glint::defaultMemoryBudget());
    {
        BudgetScope budget(kMiB);
        EXPECT_EQ(glint::memoryBudget(), kMiB);
        EXPECT_EQ(glint::memoryBudgetExceeded(kMiB, "x"), "");
        EXPECT_EQ(glint::memoryBudgetExceeded(kMiB + 1, "x"),
                  "x needs 1 MiB (1048577 bytes), more than the memory limit of 1 MiB "
                  "(--max-memory); raise it with --max-memory SIZE, e.g. --max-memory 1G");
    }
    EXPECT_EQ(glint::bytesFor(uint64_t(1) << 40, uint64_t(1) << 40), UINT64_MAX);
}

}  // namespace
