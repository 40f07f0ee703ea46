// SPDX-License-Identifier: Apache-2.0
// The host's unused-parameter check, end to end: a plugin whose schema declares a parameter that
// its factory never reads (tests/plugins/forgetful_light.cpp) must make a scene that gives it fail
// at that parameter's file:line:col, through the scene loader and through the real command line.
#include "test_support.h"

#include "scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

const std::string kForgetfulPlugin =
    std::string(GLINT_TEST_BINARY_DIR) + "/glint_forgetful_light.so";

// The built-in plugins plus the forgetful light.
const glint::PluginHost& hostWithForgetfulLight() {
    static glint::PluginHost* host = [] {
        auto* h = new glint::PluginHost;
        h->discover({kForgetfulPlugin, GLINT_TEST_PLUGIN_DIR});
        return h;
    }();
    return *host;
}

std::string sceneWithLight(const std::string& light) {
    return R"({
  "render": {"resolution": [2, 2]},
  "camera": {"type": "perspective", "position": [0, 0, 5]},
  "lights": [)" +
           light + R"(],
  "shapes": [{"type": "sphere"}]
})";
}

// "line:col" (1-based) of the first character of `marker` in `text`.
std::string lineColumnOf(const std::string& text, const std::string& marker) {
    size_t at = text.find(marker);
    EXPECT_NE(at, std::string::npos) << marker;
    int line = 1, col = 1;
    for (size_t i = 0; i < at && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return std::to_string(line) + ":" + std::to_string(col);
}

std::string loadError(const std::string& text, const std::string& fileName) {
    try {
        glint::loadSceneText(text, fileName, hostWithForgetfulLight());
    } catch (const glint::Error& e) {
        return e.what();
    }
    return "no error";
}

TEST(UnreadParameter, TheForgetfulLightLoadsWhenTheParameterIsNotGiven) {
    ASSERT_NE(hostWithForgetfulLight().find("forgetful_light"), nullptr)
        << "refused: "
        << (hostWithForgetfulLight().refused().empty()
                ? std::string("nothing")
                : hostWithForgetfulLight().refused().front());
    // The check concerns given parameters only: a schema default nobody reads is no error.
    EXPECT_EQ(
        loadError(sceneWithLight(R"({"type": "forgetful_light", "intensity": 2})"), "ok.json"),
        "no error");
}

TEST(UnreadParameter, AGivenParameterTheFactoryNeverReadsIsAnErrorAtItsPosition) {
    std::string text = sceneWithLight(R"({"type": "forgetful_light", "intensity": 2,
              "forgotten": 7.5})");
    EXPECT_EQ(loadError(text, "lights.json"),
              "lights.json:" + lineColumnOf(text, "7.5") +
                  ": error: parameter 'forgotten' of 'forgetful_light' was given but never used");
}

TEST(UnreadParameter, TheCommandLineReportsItAsBadInput) {
    std::string dir = glint::test::makeTempDir();
    std::string text = sceneWithLight(R"({"type": "forgetful_light", "forgotten": 1})");
    glint::test::writeFile(dir + "/scene.json", text);
    glint::test::CommandResult r =
        glint::test::runGlint("render '" + dir + "/scene.json' -o '" + dir +
                              "/out.exr' --quiet --plugin-path '" + kForgetfulPlugin + "'");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_EQ(r.output, dir + "/scene.json:" + lineColumnOf(text, "1}") +
                            ": error: parameter 'forgotten' of 'forgetful_light' was given but "
                            "never used\n");
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.exr"));
    std::filesystem::remove_all(dir);
}

}  // namespace
