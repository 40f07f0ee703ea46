// SPDX-License-Identifier: Apache-2.0
// Scene records: what a loader produces and the Embree layer and render loop consume.
#pragma once

#include <glint/plugin.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glint {

enum class PixelFilter { Box, Gaussian };

/// Where render space is centred (see SceneDescription::renderFromWorld).
enum class RenderSpace { Camera, World };

/// Where integrators' random numbers come from (render/samplers.h).
enum class SamplerType { Independent, Sobol };

struct RenderSettings {
    int width = 640, height = 480;
    int spp = 1;
    /// Adaptive sampling, off at 0: a pixel stops, at a multiple of minSpp samples, once the
    /// relative standard error of its luminance is below this (render/renderer.cpp).
    float noiseTarget = 0;
    int minSpp = 16;
    uint64_t seed = 0;
    PixelFilter filter = PixelFilter::Box;
    /// Standard deviation of the Gaussian filter, in pixels; its support is 4 sigma.
    float gaussianSigma = 0.5f;
    int tileSize = 16;
    /// 0: as many as the machine has.
    int threads = 0;
    RenderSpace renderSpace = RenderSpace::Camera;
    SamplerType sampler = SamplerType::Independent;
    /// Whether the albedo AOV is computed (the output writes it).
    bool albedoAov = true;
    /// Bound on OpenImageIO's shared tile cache, which every image texture reads through.
    int textureCacheMb = 1024;
};

/// One placement of a shape asset: where it stands and what it is made of.
struct ShapePlacement {
    Transform renderFromObject;
    const Material* material = nullptr;
    /// The area light this placement is when its material emits (owned by the scene's lights).
    const Light* light = nullptr;
    std::string name;
    FileLoc loc;
    /// False: shadow rays pass through it (POV-Ray's no_shadow).
    bool castsShadows = true;
};

/// A shape built once and placed any number of times. Assets are explicit: a mesh, and later a
/// subdivision cage or a glTF mesh, is one asset however many placements reference it, and a
/// triangle mesh with more than one placement becomes Embree instances of one shared BVH.
struct ShapeRecord {
    std::unique_ptr<Shape> shape;
    std::string typeName;
    FileLoc loc;
    std::vector<ShapePlacement> placements;
};

struct SceneDescription {
    std::string file;
    /// Maps world space (the importer's, already right-handed) to render space, where every
    /// record below lives. Camera-relative by default: small objects far from the world's
    /// origin keep their shape there.
    Transform renderFromWorld;
    RenderSettings render;
    Colour background{0, 0, 0};
    Colour ambientLight{1, 1, 1};
    /// Textures the materials read; declared first so that they outlive them.
    std::vector<std::unique_ptr<Texture>> textures;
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
    /// Shape assets, each with its placements.
    std::vector<ShapeRecord> shapes;
    /// What the importer could not use but rendered without, one "file: warning: ..." line
    /// each; the command line prints them.
    std::vector<std::string> warnings;
};

/// What a POV-Ray scene may ask of the parser: SDL is a programming language, so an endless
/// #while, a runaway macro or a string doubled in a loop would otherwise hang the import or
/// exhaust memory. Going past one is an error at the file:line where it happened, naming the
/// limit and `--pov-limit NAME=N`, which raises it. The defaults are 80 to 900 times what the
/// busiest of the 396 scenes of Debian's povray-examples needs (README, "POV-Ray scenes").
struct PovLimits {
    /// #while and #for bodies run, all loops of the scene together.
    uint64_t iterations = 1'000'000;
    /// Tokens read, each time it is read: loop and macro bodies count at every pass, skipped
    /// #if branches too, and each element of a new or copied array counts as one.
    uint64_t tokens = 100'000'000;
    /// Object nodes made (primitives and CSG nodes; `object { A }` counts every node of A).
    uint64_t objects = 1'000'000;
    /// Characters in one string.
    uint64_t string = 1 << 20;
    /// Elements in one array.
    uint64_t array = 1'000'000;
};

/// Command-line settings that replace the scene's.
struct SceneOverrides {
    std::optional<int> spp, threads;
    std::optional<int> width, height;
    std::optional<uint64_t> seed;
    std::optional<std::string> integrator;
    std::optional<RenderSpace> renderSpace;
    /// Which of the file's cameras to render through (a name or an index), for formats that
    /// hold several (glTF).
    std::optional<std::string> camera;
    /// Lets a scene read files outside its own folder (glTF URIs that are absolute or climb
    /// out with "..").
    bool allowExternalFiles = false;
    /// Emissive glTF materials emit only along their normal (as Mitsuba's area emitters do),
    /// not from both faces (as Cycles does and glTF's double-sided materials suggest).
    bool oneSidedEmission = false;
    /// A glTF file without punctual lights is lit by a uniform white environment unless this is
    /// false (its emissive materials, if any, are then its only light).
    bool defaultEnvironment = true;
    /// POV-Ray scenes: folders searched for #include after the scene's folder and POV-Ray's
    /// include folder.
    std::vector<std::string> includePaths;
    /// POV-Ray scenes: a feature Glint does not render is an error, not a warning.
    bool strict = false;
    /// POV-Ray scenes: bounds on the parser's work (--pov-limit).
    PovLimits povLimits;
};

class PluginHost;

/// Loads a scene file with the importer its extension names (see scene/importer.h). Every error
/// is a glint::Error at file:line:col.
SceneDescription loadScene(const std::string& path, const PluginHost& host,
                           const SceneOverrides& overrides = {});
/// Glint's JSON scene format from text; `fileName` is used in messages and paths resolve
/// relative to its folder.
SceneDescription loadSceneText(std::string_view text, const std::string& fileName,
                               const PluginHost& host, const SceneOverrides& overrides = {});

}  // namespace glint
