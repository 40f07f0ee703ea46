// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the input bytes as a POV-Ray scene (.pov), imported (not rendered) by the SDL
// importer of renderer/scene/pov/ through loadScene, as `glint info` reads one.
//
// The scene lies alone in the fuzzer's scratch folder, so #include finds POV-Ray's own include
// files (Debian's povray-includes, when installed) and nothing else: external names are refused
// as they are by default. PovLimits are lowered so that the slowest input the limits allow still
// takes well under libFuzzer's hang threshold under the sanitizers; the defaults are the same
// code with larger numbers.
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
    const std::string pov = glint::fuzz::writeScratchFile("fuzz_pov", "fuzz.pov", data, size);
    glint::fuzz::expectOnlyGlintErrors("fuzz_pov", [&] {
        glint::SceneOverrides overrides;
        overrides.renderSpace = glint::RenderSpace::World;
        glint::PovLimits& limits = overrides.povLimits;
        limits.iterations = 10'000;
        limits.tokens = 30'000;
        limits.objects = 10'000;
        limits.string = 10'000;
        limits.array = 10'000;
        glint::SceneDescription scene = glint::loadScene(pov, glint::fuzz::host(), overrides);
        (void)scene;
    });
    return 0;
}
