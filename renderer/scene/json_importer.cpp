// SPDX-License-Identifier: Apache-2.0
// Glint's JSON scene format. The top level holds the render settings and one list or object per
// kind of scene object; every object names its plugin type with "type". This front end only
// translates JSON into object descriptions: the SceneBuilder creates, checks and places them.
#include "scene/importer.h"
#include "scene/json.h"
#include "scene/json_values.h"
#include "scene/param_builder.h"

#include <array>
#include <filesystem>

namespace glint {

namespace {

constexpr std::array<std::string_view, 7> kSections = {
    "render", "camera", "integrator", "output", "lights", "materials", "shapes"};
constexpr std::array<std::string_view, 1> kNameKey = {"name"};
constexpr std::array<std::string_view, 4> kShapeKeys = {"name", "material", "transform",
                                                        "instances"};

const std::vector<json::Value>& listOf(const json::Value* v, const char* section) {
    static const std::vector<json::Value> empty;
    if (!v) return empty;
    if (!v->isArray()) throwError(v->loc, std::string("\"") + section + "\" must be an array");
    return v->array;
}

std::string nameOf(const json::Value& v) {
    const json::Value* n = v.find("name");
    if (!n) return {};
    if (!n->isString() || n->string.empty())
        throwError(n->loc, "\"name\" must be a non-empty string");
    return n->string;
}

// The members of `v` except `skip`, as parameters.
ParamSet paramsOf(const json::Value& v, std::span<const std::string_view> skip) {
    return objectFromJson(v, "", skip, false).params;
}

// {"type": "gltf", "file": ..., "transform": ...}: a glTF file's meshes, materials and punctual
// lights, placed by the transform; its cameras are not used.
void placeGltf(const json::Value& s, SceneBuilder& builder) {
    for (const json::Member& m : s.object)
        if (m.key != "type" && m.key != "file" && m.key != "transform")
            throwError(m.keyLoc, "unknown key \"" + m.key +
                                     "\" for a glTF file (known: type, file, transform)");
    const json::Value* file = s.find("file");
    if (!file || !file->isString() || file->string.empty())
        throwError(file ? file->loc : s.loc, "a \"gltf\" shape needs \"file\", a file name");
    std::filesystem::path path(file->string);
    if (path.is_relative()) path = std::filesystem::path(builder.sceneFile()).parent_path() / path;
    const json::Value* transform = s.find("transform");
    placeGltfFile(path.lexically_normal().string(),
                  transform ? transformFromValue(fromJson(*transform)) : Transform{}, builder);
}

void importShapes(const json::Value* v, const json::Value& root, SceneBuilder& builder) {
    const std::vector<json::Value>& list = listOf(v, "shapes");
    if (list.empty()) throwError(v ? v->loc : root.loc, "the scene has no shapes");
    for (const json::Value& s : list) {
        if (const json::Value* type = s.find("type");
            type && type->isString() && type->string == "gltf") {
            placeGltf(s, builder);
            continue;
        }
        std::string name = nameOf(s);
        size_t asset = builder.addShape(objectFromJson(s, "shape", kShapeKeys));
        std::string material;
        FileLoc materialLoc = s.loc;
        if (const json::Value* m = s.find("material")) {
            if (!m->isString()) throwError(m->loc, "\"material\" must name a material");
            material = m->string;
            materialLoc = m->loc;
        }
        const json::Value* transform = s.find("transform");
        const json::Value* instances = s.find("instances");
        if (transform && instances)
            throwError(instances->loc,
                       "give either \"transform\" or \"instances\" (a list of transforms)");
        if (instances) {
            if (!instances->isArray() || instances->array.empty())
                throwError(instances->loc, "\"instances\" must be a non-empty list of transforms");
            for (const json::Value& t : instances->array)
                builder.placeShape(asset, transformFromValue(fromJson(t)), material, materialLoc,
                                   name, s.loc);
        } else {
            builder.placeShape(asset,
                               transform ? transformFromValue(fromJson(*transform)) : Transform{},
                               material, materialLoc, name, s.loc);
        }
    }
}

void importRoot(const json::Value& root, SceneBuilder& builder) {
    if (!root.isObject()) throwError(root.loc, "a scene file is a JSON object");
    builder.setSceneParams(paramsOf(root, kSections), root.loc);
    const json::Value* render = root.find("render");
    if (render && !render->isObject()) throwError(render->loc, "expected an object");
    builder.setRenderParams(render ? paramsOf(*render, {}) : ParamSet{},
                            render ? render->loc : root.loc);
    for (const json::Value& m : listOf(root.find("materials"), "materials")) {
        std::string name = nameOf(m);
        if (name.empty()) throwError(m.loc, "a material needs a \"name\" to be referred to");
        builder.addMaterial(name, m.find("name")->loc, objectFromJson(m, "material", kNameKey));
    }
    for (const json::Value& l : listOf(root.find("lights"), "lights"))
        builder.addLight(objectFromJson(l, "light", kNameKey));
    const json::Value* camera = root.find("camera");
    if (!camera) throwError(root.loc, "the scene has no \"camera\"");
    builder.setCamera(objectFromJson(*camera, "camera", {}));
    if (const json::Value* v = root.find("integrator"))
        builder.setIntegrator(objectFromJson(*v, "integrator", {}));
    if (const json::Value* v = root.find("output"))
        builder.setOutput(objectFromJson(*v, "output", {}));
    importShapes(root.find("shapes"), root, builder);
}

}  // namespace

void importJsonScene(const std::string& path, SceneBuilder& builder) {
    importRoot(json::parseFile(path), builder);
}

void importJsonText(std::string_view text, SceneBuilder& builder) {
    importRoot(json::parse(text, builder.sceneFile()), builder);
}

}  // namespace glint
