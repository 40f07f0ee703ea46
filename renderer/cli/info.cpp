// SPDX-License-Identifier: Apache-2.0
#include "cli/info.h"

#include "scene/gltf_load.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace glint {

namespace {

bool isGltf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".gltf" || ext == ".glb";
}

void printGltfCounts(const std::string& path, const SceneOverrides& overrides, std::FILE* out) {
    gltf::LoadOptions options;
    options.allowExternalFiles = overrides.allowExternalFiles;
    tinygltf::Model m = gltf::load(path, options);
    size_t primitives = 0;
    for (const tinygltf::Mesh& mesh : m.meshes) primitives += mesh.primitives.size();
    std::fprintf(out,
                 "glTF file:    %zu nodes, %zu meshes (%zu primitives), %zu materials, "
                 "%zu textures, %zu images, %zu cameras, %zu punctual lights, %zu animations, "
                 "%zu skins\n",
                 m.nodes.size(), m.meshes.size(), primitives, m.materials.size(), m.textures.size(),
                 m.images.size(), m.cameras.size(), m.lights.size(), m.animations.size(),
                 m.skins.size());
    std::string used, required;
    for (const std::string& e : m.extensionsUsed) used += (used.empty() ? "" : ", ") + e;
    for (const std::string& e : m.extensionsRequired)
        required += (required.empty() ? "" : ", ") + e;
    std::fprintf(out, "extensions:   %s%s%s\n", used.empty() ? "none" : used.c_str(),
                 required.empty() ? "" : "; required: ", required.c_str());
}

}  // namespace

void printSceneInfo(const std::string& path, const PluginHost& host,
                    const SceneOverrides& overrides, std::FILE* out) {
    SceneDescription scene = loadScene(path, host, overrides);
    std::fprintf(out, "scene:        %s\n", path.c_str());
    if (isGltf(path)) printGltfCounts(path, overrides, out);

    size_t placements = 0, triangles = 0, meshes = 0;
    for (const ShapeRecord& r : scene.shapes) {
        placements += r.placements.size();
        NativeGeometry native = r.shape->nativeGeometry();
        if (native.type == NativeGeometry::Type::Triangles && native.mesh) {
            ++meshes;
            triangles += size_t(native.mesh->triangleCount()) * r.placements.size();
        }
    }
    std::fprintf(out,
                 "imported:     %zu shape assets (%zu triangle meshes), %zu placements, "
                 "%zu triangles placed\n",
                 scene.shapes.size(), meshes, placements, triangles);
    size_t infinite = 0;
    for (const auto& l : scene.lights) infinite += l->isInfinite();
    size_t emissive = 0;
    for (const ShapeRecord& r : scene.shapes)
        for (const ShapePlacement& p : r.placements) emissive += p.light != nullptr;
    std::fprintf(out,
                 "              %zu materials, %zu textures, %zu lights (%zu emissive "
                 "placements, %zu at infinity)\n",
                 scene.materials.size(), scene.textures.size(), scene.lights.size(), emissive,
                 infinite);
    std::fprintf(out, "rendering:    %s integrator, %s output, %dx%d, %d spp\n",
                 scene.integratorType.c_str(), scene.outputType.c_str(), scene.render.width,
                 scene.render.height, scene.render.spp);
    if (scene.warnings.empty()) {
        std::fprintf(out, "not used:     nothing\n");
    } else {
        std::fprintf(out, "not used:\n");
        for (const std::string& w : scene.warnings) std::fprintf(out, "  %s\n", w.c_str());
    }
}

}  // namespace glint
