// SPDX-License-Identifier: Apache-2.0
// Helpers for tests that run scenes and plugins in-process.
#pragma once

#include "accel/embree_scene.h"
#include "host/plugin_host.h"
#include "render/renderer.h"
#include "scene/scene.h"

#include <glint/glint.h>

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace glint::test {

/// The plugin host with every plugin of the build tree loaded (shared by all tests).
const PluginHost& host();

/// Creates an object of registered type `type` from the JSON object text `paramsJson`
/// (e.g. R"({"radius": 2})"), validating parameters exactly as a scene file would.
std::shared_ptr<Object> createObject(Kind kind, const std::string& type,
                                     const std::string& paramsJson);

/// Loads a scene from JSON text; relative paths resolve against `directory`. In-process tests
/// shoot rays in world coordinates at the render-space scene, so render space is the world
/// unless `space` says otherwise (nullopt: as the scene says, camera by default).
SceneDescription loadScene(const std::string& json, const std::string& directory = ".",
                           std::optional<RenderSpace> space = RenderSpace::World);

/// Builds the Embree scene and renders; `threads` overrides the scene's setting when > 0.
RenderResult render(const SceneDescription& scene, int threads = 0);

/// The message of the glint::Error that `f` throws, or "no error".
std::string errorOf(const std::function<void()>& f);

/// Linear RGB of pixel (x, y).
Colour pixel(const Image& image, int x, int y);

/// A fresh empty directory under the system temp directory.
std::string makeTempDir();

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);
/// Writes a 4x2 8-bit PNG with 3 or 4 channels, the image tests' known texels: column i has
/// red i * 64 + 32, green is 200 on row 0 and 50 on row 1, blue 128 everywhere, and alpha (with
/// 4 channels) 255 on row 0 and 0 on row 1. Returns `path`; a test fails if it cannot be written.
std::string writeTestPng(const std::string& path, int channels = 3);

/// Uniformly distributed unit vector.
Vec3f randomUnit(std::mt19937& rng);

/// Every crossing of `shape` (primitive 0) along `ray`, found as CSG and transmissive shadows
/// find them: each call's tMin is the last hit's t. At most `most` of them.
std::vector<ShapeHit> crossingsAlong(const Shape& shape, const Ray& ray, size_t most = 64);

struct CommandResult {
    int status = -1;     // exit status; -1 if the program did not exit normally
    std::string output;  // stdout and stderr together
};
/// Runs the built glint program with `args` (a shell-quoted string).
CommandResult runGlint(const std::string& args);

}  // namespace glint::test
