// SPDX-License-Identifier: Apache-2.0
// The command line's listing, description and statistics, through the real program.
#include "test_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

glint::test::CommandResult run(const std::string& args) {
    return glint::test::runGlint(args);
}

TEST(Cli, PluginsListsEveryTypeWithKindAndFile) {
    auto o = run("plugins");
    ASSERT_EQ(o.status, 0) << o.output;
    for (const char* row :
         {R"(\nshape +sphere +analytic sphere.*glint_sphere\.so\n)",
          R"(\nintegrator +whitted .*glint_whitted\.so\n)", R"(\noutput +oiio .*glint_oiio\.so\n)",
          R"(\ncamera +perspective .*\n)", R"(\nlight +spot .*\n)", R"(\nmaterial +classic .*\n)"})
        EXPECT_TRUE(std::regex_search(o.output, std::regex(row))) << row << "\n" << o.output;
    EXPECT_NE(o.output.find("glint_sphere.so"), std::string::npos);
}

TEST(Cli, InfoSaysWhatAGltfFileImportsAs) {
    auto o = run("info '" + std::string(GLINT_SOURCE_DIR) + "/scenes/gltf/Box/Box.glb'");
    ASSERT_EQ(o.status, 0) << o.output;
    for (const char* line :
         {"glTF file:    2 nodes, 1 meshes (1 primitives), 1 materials, 0 textures",
          "imported:     1 shape assets (1 triangle meshes), 1 placements, 12 triangles placed",
          "1 materials, 0 textures, 1 lights (0 emissive placements, 1 at infinity)",
          "rendering:    path integrator, oiio output, 640x480, 64 spp", "not used:     nothing"})
        EXPECT_NE(o.output.find(line), std::string::npos) << line << "\n" << o.output;
    auto bad = run("info /nonexistent/model.glb");
    EXPECT_EQ(bad.status, 2) << bad.output;
}

TEST(Cli, DescribeListsParametersWithTypesAndDefaults) {
    auto o = run("describe sphere");
    ASSERT_EQ(o.status, 0) << o.output;
    EXPECT_NE(o.output.find("radius"), std::string::npos);
    EXPECT_NE(o.output.find("float"), std::string::npos);
    auto bad = run("describe nosuchtype");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.output.find("no plugin registers a type 'nosuchtype'"), std::string::npos);
}

TEST(Cli, StatsCountRaysAndOverridesApply) {
    std::string dir = glint::test::makeTempDir();
    std::string scene = dir + "/s.json";
    std::ofstream(scene)
        << R"({"camera": {"type": "perspective", "position": [0, 0, 4], "look_at": [0, 0, 0]},
      "materials": [{"name": "m", "type": "classic", "reflection": 0.5}],
      "lights": [{"type": "point", "position": [0, 4, 4]}],
      "shapes": [{"type": "sphere", "material": "m"}]})";
    auto o = run("render " + scene + " -o " + dir +
                 "/out.exr --resolution 32x24 --spp 2 --seed 9 --threads 2 --stats " + dir +
                 "/stats.json");
    ASSERT_EQ(o.status, 0) << o.output;
    std::ifstream in(dir + "/stats.json");
    nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["rays"]["camera"], 32 * 24 * 2);
    EXPECT_GT(j["rays"]["shadow"].get<int>(), 0);
    EXPECT_GT(j["rays"]["reflection"].get<int>(), 0);
    EXPECT_EQ(j["rays"]["refraction"], 0);
    EXPECT_EQ(j["rays"]["total"].get<int>(), j["rays"]["camera"].get<int>() +
                                                 j["rays"]["shadow"].get<int>() +
                                                 j["rays"]["reflection"].get<int>());
    EXPECT_EQ(j["paths"]["vertices"], 0);  // Whitted traces no paths
    EXPECT_EQ(j["spp"], 2);
    EXPECT_EQ(j["seed"], 9);
    EXPECT_EQ(j["threads"], 2);
    EXPECT_GT(j["rays_per_second"].get<double>(), 0);
    EXPECT_GT(j["peak_memory_bytes"].get<double>(), 1e6);
    for (const char* key :
         {"parse_seconds", "bvh_build_seconds", "render_seconds", "render_cpu_seconds"})
        EXPECT_GE(j[key].get<double>(), 0) << key;
    // Without a terminal, progress is plain lines.
    EXPECT_NE(o.output.find("glint: render 100%"), std::string::npos) << o.output;
    std::filesystem::remove_all(dir);
}

}  // namespace

namespace {

// Every scene Glint ships (README images, the default scene, the Cornell box) still loads and
// renders: a small image of one sample per pixel, written as EXR, exit status 0.
TEST(Cli, EveryShippedSceneRenders) {
    std::string dir = glint::test::makeTempDir();
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(GLINT_SOURCE_DIR "/scenes")) {
        if (entry.path().extension() != ".json") continue;
        ++scenes;
        std::string out = dir + "/" + entry.path().stem().string() + ".exr";
        glint::test::CommandResult r =
            glint::test::runGlint("render '" + entry.path().string() + "' -o '" + out +
                                  "' --resolution 32x24 --spp 1 --quiet");
        EXPECT_EQ(r.status, 0) << entry.path() << ":\n" << r.output;
        EXPECT_TRUE(std::filesystem::exists(out)) << entry.path();
    }
    EXPECT_GE(scenes, 4);
}

}  // namespace
