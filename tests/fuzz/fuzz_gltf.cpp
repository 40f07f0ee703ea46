// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the input bytes as a glTF file imported through Glint's glTF importer
// (scene/gltf_*), by way of loadScene, which picks the importer by extension: ".gltf" when the
// input starts with '{' (JSON), ".glb" otherwise. The file is written to this process's scratch
// directory, so URIs relative to it find nothing and others are refused.
#include "fuzz_support.h"
#include "scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>

// Called once before the first input (by libFuzzer, and by replay_main.cpp): loads the plugins
// up front, so that libFuzzer counts their coverage from the start.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    glint::fuzz::host();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool json = size > 0 && data[0] == '{';
    const std::string path =
        glint::fuzz::writeScratchFile("fuzz_gltf", json ? "fuzz.gltf" : "fuzz.glb", data, size);
    glint::fuzz::expectOnlyGlintErrors("fuzz_gltf", [&] {
        glint::SceneDescription scene = glint::loadScene(path, glint::fuzz::host());
        (void)scene;
    });
    return 0;
}
