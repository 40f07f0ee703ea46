// SPDX-License-Identifier: Apache-2.0
// Scene records: what a loader produces and the Embree layer and render loop consume.
#pragma once

#include <glint/plugin.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

enum class PixelFilter { Box, Gaussian };

struct RenderSettings {
    int width = 640, height = 480;
    int spp = 1;
    uint64_t seed = 0;
    PixelFilter filter = PixelFilter::Box;
    /// Standard deviation of the Gaussian filter, in pixels; its support is 3 sigma.
    float gaussianSigma = 0.5f;
    int tileSize = 16;
    /// 0: as many as the machine has.
    int threads = 0;
};

/// One shape placed in the scene one or more times. Triangle meshes placed more than once
/// become Embree instances of one shared mesh.
struct ShapeRecord {
    std::unique_ptr<Shape> shape;
    std::string typeName;
    std::string name;
    const Material* material = nullptr;
    std::vector<Transform> renderFromObject;
    FileLoc loc;
};

struct SceneDescription {
    std::string file;
    RenderSettings render;
    Colour background{0, 0, 0};
    Colour ambientLight{1, 1, 1};
    std::unique_ptr<Camera> camera;
    std::unique_ptr<Integrator> integrator;
    std::string integratorType;
    std::unique_ptr<Output> output;
    std::string outputType;
    /// The scene's own output file, used when the command line gives none.
    std::string outputFile;
    std::vector<std::unique_ptr<Light>> lights;
    std::vector<std::unique_ptr<Material>> materials;
    std::map<std::string, Material*> namedMaterials;
    std::vector<ShapeRecord> shapes;
};

/// Command-line settings that replace the scene's.
struct SceneOverrides {
    std::optional<int> spp, threads;
    std::optional<int> width, height;
    std::optional<uint64_t> seed;
    std::optional<std::string> integrator;
};

class PluginHost;

/// Loads Glint's JSON scene format (see README). Every error is a glint::Error at file:line:col.
SceneDescription loadScene(const std::string& path, const PluginHost& host,
                           const SceneOverrides& overrides = {});
/// The same from text; `fileName` is used in messages and paths resolve relative to its folder.
SceneDescription loadSceneText(std::string_view text, const std::string& fileName,
                               const PluginHost& host, const SceneOverrides& overrides = {});

}  // namespace glint
