// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the input bytes as a Wavefront OBJ file, read by both of Glint's OBJ readers
// — the `mesh` shape's (v, vt, vn, f, polygons fanned) and the `subdiv` shape's cage reader (v, f,
// checked for a manifold cage) — through a JSON scene that names the file, so each reader is
// reached the way a user's scene reaches it.
#include "fuzz_support.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    glint::fuzz::host();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    glint::fuzz::writeScratchFile("fuzz_obj", "fuzz.obj", data, size);
    // One scene per reader: the first reader's refusal must not hide the second's behaviour.
    for (const char* shape :
         {R"({"type": "mesh", "file": "fuzz.obj"})", R"({"type": "subdiv", "file": "fuzz.obj"})"}) {
        const std::string scene =
            std::string(R"({"camera": {"type": "perspective"}, "shapes": [)") + shape + "]}";
        glint::fuzz::expectOnlyGlintErrors("fuzz_obj", [&] {
            glint::SceneOverrides overrides;
            overrides.renderSpace = glint::RenderSpace::World;
            glint::SceneDescription loaded = glint::loadSceneText(
                scene, (glint::fuzz::scratchDir() / "fuzz-scene.json").string(),
                glint::fuzz::host(), overrides);
            (void)loaded;
        });
    }
    return 0;
}
