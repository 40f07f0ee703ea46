// SPDX-License-Identifier: Apache-2.0
#include "test_support.h"

#include "scene/json.h"

#include <filesystem>
#include <random>

namespace glint::test {

const PluginHost& host() {
    static PluginHost* instance = [] {
        auto* h = new PluginHost;
        h->discover({GLINT_TEST_PLUGIN_DIR});
        return h;
    }();
    return *instance;
}

std::shared_ptr<Object> createObject(Kind kind, const std::string& type,
                                     const std::string& paramsJson) {
    json::Value v = json::parse(paramsJson, "<test>");
    if (!v.isObject()) throwError(v.loc, "expected an object");
    json::Value name;
    name.type = json::Type::String;
    name.string = type;
    name.loc = v.loc;
    v.object.insert(v.object.begin(), json::Member{"type", v.loc, name});
    static constexpr std::string_view kReserved[] = {"type"};
    ParamBuildOptions options{kReserved, {}, "."};
    return std::shared_ptr<Object>(host().create(kind, v, options));
}

SceneDescription loadScene(const std::string& json, const std::string& directory) {
    return loadSceneText(json, (std::filesystem::path(directory) / "test-scene.json").string(),
                         host());
}

RenderResult render(const SceneDescription& scene, int threads) {
    EmbreeScene accel(scene);
    RenderSettings settings = scene.render;
    if (threads > 0) settings.threads = threads;
    return renderImage(*scene.camera, *scene.integrator, accel, settings, false);
}

Colour pixel(const Image& image, int x, int y) {
    const float* p = &image.rgba[4 * (size_t(y) * size_t(image.width) + size_t(x))];
    return {p[0], p[1], p[2]};
}

std::string makeTempDir() {
    static std::mt19937_64 rng(std::random_device{}());
    for (;;) {
        auto dir = std::filesystem::temp_directory_path() /
                   ("glint-test-" + std::to_string(rng() % 100000000));
        if (std::filesystem::create_directory(dir)) return dir.string();
    }
}

}  // namespace glint::test
