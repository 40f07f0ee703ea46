// SPDX-License-Identifier: Apache-2.0
#include "test_support.h"

#include "scene/json.h"
#include "scene/json_values.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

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
    ObjectDesc desc = objectFromJson(json::parse(paramsJson, "<test>"), kindName(kind), {}, false);
    desc.type = type;
    return std::shared_ptr<Object>(host().create(kind, desc));
}

SceneDescription loadScene(const std::string& json, const std::string& directory,
                           std::optional<RenderSpace> space) {
    SceneOverrides overrides;
    overrides.renderSpace = space;
    return loadSceneText(json, (std::filesystem::path(directory) / "test-scene.json").string(),
                         host(), overrides);
}

RenderResult render(const SceneDescription& scene, int threads) {
    EmbreeScene accel(scene);
    RenderSettings settings = scene.render;
    if (threads > 0) settings.threads = threads;
    return renderImage(*scene.camera, *scene.integrator, accel, settings, false);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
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

std::string writeTestPng(const std::string& path, int channels) {
    auto out = OIIO::ImageOutput::create(path);
    EXPECT_TRUE(out) << path;
    if (!out) return path;
    OIIO::ImageSpec spec(4, 2, channels, OIIO::TypeDesc::UINT8);
    std::vector<unsigned char> px;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            px.push_back(static_cast<unsigned char>(x * 64 + 32));
            px.push_back(y == 0 ? 200 : 50);
            px.push_back(128);
            if (channels == 4) px.push_back(y == 0 ? 255 : 0);
        }
    EXPECT_TRUE(out->open(path, spec)) << path;
    EXPECT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data())) << path;
    out->close();
    return path;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::vector<ShapeHit> crossingsAlong(const Shape& shape, const Ray& ray, size_t most) {
    std::vector<ShapeHit> out;
    ShapeHit h;
    float t = 0;
    while (out.size() < most &&
           shape.intersect(0, ray, t, std::numeric_limits<float>::infinity(), &h)) {
        out.push_back(h);
        t = h.t;
    }
    return out;
}

Vec3f randomUnit(std::mt19937& rng) {
    std::normal_distribution<float> n;
    for (;;) {
        Vec3f v{n(rng), n(rng), n(rng)};
        float l = length(v);
        if (l > 1e-3f) return v / l;
    }
}

CommandResult runGlint(const std::string& args) {
    std::string cmd = std::string(GLINT_TEST_GLINT_EXE) + " " + args + " 2>&1";
    CommandResult r;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

}  // namespace glint::test
