// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the input bytes as a Glint JSON scene, loaded (not rendered) through
// loadSceneText, the entry point the tests use (tests/support/test_support.cpp).
#include "fuzz_support.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

// Called once before the first input (by libFuzzer, and by replay_main.cpp): loads the plugins
// up front, so that libFuzzer counts their coverage from the start.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    glint::fuzz::host();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    glint::fuzz::expectOnlyGlintErrors("fuzz_json_scene", [&] {
        glint::SceneOverrides overrides;
        overrides.renderSpace = glint::RenderSpace::World;
        glint::SceneDescription scene =
            glint::loadSceneText(text, (glint::fuzz::scratchDir() / "fuzz-scene.json").string(),
                                 glint::fuzz::host(), overrides);
        (void)scene;
    });
    return 0;
}
