// SPDX-License-Identifier: Apache-2.0
// The glTF 2.0 front end (.gltf, .glb): tinygltf reads the file (scene/gltf_load.cpp), this file
// walks the node hierarchy of the chosen scene and describes to the SceneBuilder what it finds.
// Each triangle primitive of a glTF mesh is one mesh asset (or a subdiv cage, when its extras
// ask: scene/gltf_subdiv.h), placed once per node (and per EXT_mesh_gpu_instancing instance)
// that uses the mesh, so Embree instances it. glTF's world is
// Glint's (right-handed, +Y up, metres): no conversion.
#include "scene/gltf_accessor.h"
#include "scene/gltf_load.h"
#include "scene/gltf_objects.h"
#include "scene/gltf_primitive.h"
#include "scene/importer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace glint {

namespace {

using gltf::fail;
using gltf::pointer;

using gltf::Box;
using gltf::quotedName;

// The matrix of a node's local transform: `matrix` (column-major) or T * R * S.
Matrix4 localMatrix(const tinygltf::Node& n, const std::string& file, const std::string& ptr) {
    Matrix4 m;
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16) fail(file, "needs 16 numbers", ptr + "/matrix");
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m.m[r][c] = n.matrix[size_t(c) * 4 + size_t(r)];
        if (m.m[3][0] != 0 || m.m[3][1] != 0 || m.m[3][2] != 0 || m.m[3][3] != 1)
            fail(file, "is not affine: its last row must be 0 0 0 1", ptr + "/matrix");
        return m;
    }
    auto sized = [&](const std::vector<double>& v, size_t size, const char* key) {
        if (!v.empty() && v.size() != size)
            fail(file, "needs " + std::to_string(size) + " numbers", ptr + "/" + key);
        return !v.empty();
    };
    Vec3d t{0, 0, 0}, s{1, 1, 1};
    double q[4] = {0, 0, 0, 1};  // x, y, z, w
    if (sized(n.translation, 3, "translation"))
        t = {n.translation[0], n.translation[1], n.translation[2]};
    if (sized(n.scale, 3, "scale")) s = {n.scale[0], n.scale[1], n.scale[2]};
    if (sized(n.rotation, 4, "rotation")) {
        double len = std::sqrt(n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                               n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3]);
        // Unit by the spec; exporters round, so the quaternion is normalised rather than refused.
        if (!(len > 0) || !std::isfinite(len))
            fail(file, "is not a rotation quaternion", ptr + "/rotation");
        for (int i = 0; i < 4; ++i) q[i] = n.rotation[size_t(i)] / len;
    }
    double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i][j] = r[i][j] * s[j];
        m.m[i][3] = t[i];
    }
    return m;
}

bool finite(const Matrix4& m) {
    for (const auto& row : m.m)
        for (double v : row)
            if (!std::isfinite(v)) return false;
    return true;
}

// Render space is single precision: a placement, and its inverse, must fit in it (as the JSON
// front end's transforms must).
bool fitsFloat(const Transform& t) {
    for (const Matrix4* m : {&t.matrix(), &t.inverseMatrix()})
        for (const auto& row : m->m)
            for (double v : row)
                if (!(std::abs(v) <= double(std::numeric_limits<float>::max()))) return false;
    return true;
}

std::string joined(const std::set<std::string>& items) {
    std::string s;
    for (const std::string& i : items) s += (s.empty() ? "" : ", ") + i;
    return s;
}

class GltfImporter {
  public:
    /// `worldFromFile`: the file is placed into another front end's scene (placeGltfFile).
    GltfImporter(const std::string& path, SceneBuilder& builder,
                 std::optional<Matrix4> worldFromFile = std::nullopt)
        : file_(path), loc_{path}, builder_(builder), worldFromFile_(worldFromFile) {}

    void run();

  private:
    struct Primitive {
        size_t asset;
        std::string material;
        Box bounds;
    };
    struct PlacedCamera {
        size_t camera, node;
        Matrix4 world;
    };
    enum class NodeState : unsigned char { Unseen, OnPath, Done };

    void warn(const std::string& message) { builder_.warn(loc_, message); }
    void warnUnsupported();
    std::vector<std::pair<size_t, std::string>> roots();
    void visit(size_t root, const std::string& from);
    void placeNode(size_t index, const Matrix4& world);
    std::vector<Matrix4> instances(const tinygltf::Node& node, size_t index, const Matrix4& world);
    const std::vector<Primitive>& mesh(size_t index);
    std::optional<Primitive> primitive(size_t meshIndex, size_t primIndex);
    std::string material(int index, const std::string& from);
    void chooseCamera();

    std::string file_;
    FileLoc loc_;
    SceneBuilder& builder_;
    std::optional<Matrix4> worldFromFile_;
    tinygltf::Model model_;
    std::optional<gltf::AccessorReader> reader_;
    std::optional<gltf::TextureImporter> textures_;
    std::optional<double> aspect_;  // of the chosen camera, when it gives one
    std::map<size_t, std::vector<Primitive>> meshes_;
    std::map<int, std::string> materials_;
    std::vector<PlacedCamera> cameras_;
    std::vector<NodeState> nodeState_;
    size_t lights_ = 0;
    Box bounds_;
    // What is skipped or not applied, reported once each after the walk.
    gltf::PrimitiveNotes notes_;
    std::set<std::string> ranged_;
    size_t singularPlacements_ = 0;
};

void GltfImporter::warnUnsupported() {
    const tinygltf::Model& m = model_;
    if (!m.animations.empty())
        warn(std::to_string(m.animations.size()) +
             " animation(s) not played: rendering the rest pose");
    if (!m.skins.empty())
        warn(std::to_string(m.skins.size()) + " skin(s) not applied: rendering the rest pose");
    std::set<std::string> ignored;
    for (const std::string& e : m.extensionsUsed)
        if (!gltf::isSupportedExtension(e)) ignored.insert(e);
    if (!ignored.empty()) warn("extensions not supported, ignored: " + joined(ignored));
    std::set<std::string> textured;
    for (size_t i = 0; i < m.materials.size(); ++i) {
        const tinygltf::Material& mat = m.materials[i];
        std::string name = quotedName(mat.name, pointer("materials", i));
        std::vector<std::string> slots = gltf::unappliedTextureSlots(mat);
        if (!slots.empty()) {
            std::string list;
            for (const std::string& s : slots) list += (list.empty() ? "" : ", ") + s;
            textured.insert(std::string(name).append(" (").append(list).append(")"));
        }
    }
    if (!textured.empty()) warn("textures not applied: " + joined(textured));
}

// The root nodes of scenes[scene], the first scene without one, or every parentless node of a
// file without scenes; each with the JSON pointer that names it.
std::vector<std::pair<size_t, std::string>> GltfImporter::roots() {
    std::vector<std::pair<size_t, std::string>> out;
    if (model_.scenes.empty()) {
        std::vector<bool> child(model_.nodes.size());
        for (const tinygltf::Node& n : model_.nodes)
            for (int c : n.children)
                if (c >= 0 && size_t(c) < child.size()) child[size_t(c)] = true;
        for (size_t i = 0; i < child.size(); ++i)
            if (!child[i]) out.emplace_back(i, pointer("nodes", i));
        return out;
    }
    int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (size_t(scene) >= model_.scenes.size())
        fail(file_, "scene " + std::to_string(scene) + " does not exist", "/scene");
    std::string nodes = pointer("scenes", size_t(scene)) + "/nodes/";
    for (int n : model_.scenes[size_t(scene)].nodes) {
        std::string ptr = nodes + std::to_string(out.size());
        if (n < 0 || size_t(n) >= model_.nodes.size())
            fail(file_, "node " + std::to_string(n) + " does not exist", ptr);
        out.emplace_back(size_t(n), ptr);
    }
    return out;
}

// Depth first with an explicit stack, so that a deep hierarchy cannot exhaust the call stack; a
// node met again is a cycle (on the current path) or a second parent (the spec's nodes form
// disjoint trees).
void GltfImporter::visit(size_t root, const std::string& from) {
    std::vector<NodeState>& state = nodeState_;
    if (state.empty()) state.assign(model_.nodes.size(), NodeState::Unseen);
    struct Frame {
        size_t node;
        size_t next = 0;
        Matrix4 world;
    };
    std::vector<Frame> stack;
    auto enter = [&](size_t node, const Matrix4& parent, const std::string& ref) {
        if (state[node] == NodeState::OnPath)
            fail(
                file_,
                "node " + std::to_string(node) + " is its own ancestor: the node graph has a cycle",
                ref);
        if (state[node] == NodeState::Done)
            fail(file_, "node " + std::to_string(node) + " has more than one parent", ref);
        std::string ptr = pointer("nodes", node);
        Matrix4 world = parent * localMatrix(model_.nodes[node], file_, ptr);
        if (!finite(world)) fail(file_, "the node's world transform is not finite", ptr);
        state[node] = NodeState::OnPath;
        placeNode(node, world);
        stack.push_back({node, 0, world});
    };
    enter(root, worldFromFile_ ? *worldFromFile_ : Matrix4{}, from);
    while (!stack.empty()) {
        Frame& f = stack.back();
        const std::vector<int>& children = model_.nodes[f.node].children;
        if (f.next == children.size()) {
            state[f.node] = NodeState::Done;
            stack.pop_back();
            continue;
        }
        size_t k = f.next++;
        std::string ref = pointer("nodes", f.node) + "/children/" + std::to_string(k);
        int child = children[k];
        if (child < 0 || size_t(child) >= model_.nodes.size())
            fail(file_, "node " + std::to_string(child) + " does not exist", ref);
        Matrix4 world = f.world;  // `f` dangles once enter() grows the stack
        enter(size_t(child), world, ref);
    }
}

// The node's placements: its world transform, or one per EXT_mesh_gpu_instancing instance.
std::vector<Matrix4> GltfImporter::instances(const tinygltf::Node& node, size_t index,
                                             const Matrix4& world) {
    auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end() || !ext->second.Has("attributes")) return {world};
    const tinygltf::Value& attributes = ext->second.Get("attributes");
    std::string ptr = pointer("nodes", index) + "/extensions/EXT_mesh_gpu_instancing/attributes";
    std::map<std::string, gltf::AccessorData> data;
    size_t count = 0;
    for (const char* key : {"TRANSLATION", "ROTATION", "SCALE"}) {
        if (!attributes.Has(key)) continue;
        const tinygltf::Value& v = attributes.Get(key);
        std::string at = ptr + "/" + key;
        if (!v.IsInt()) fail(file_, "must be an accessor index", at);
        int type = std::string_view(key) == "ROTATION" ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
        gltf::AccessorData d = reader_->read(v.GetNumberAsInt(), {type}, at);
        if (count != 0 && d.count != count)
            fail(file_,
                 "has " + std::to_string(d.count) + " instances, the other attributes " +
                     std::to_string(count),
                 at);
        count = d.count;
        data[key] = std::move(d);
    }
    if (count == 0) return {world};
    std::vector<Matrix4> out;
    out.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        tinygltf::Node trs;
        auto component = [&](const char* key, size_t n, std::vector<double>* dst) {
            if (auto it = data.find(key); it != data.end())
                dst->assign(it->second.values.begin() + std::ptrdiff_t(i * n),
                            it->second.values.begin() + std::ptrdiff_t((i + 1) * n));
        };
        component("TRANSLATION", 3, &trs.translation);
        component("ROTATION", 4, &trs.rotation);
        component("SCALE", 3, &trs.scale);
        out.push_back(world * localMatrix(trs, file_, ptr));
    }
    return out;
}

void GltfImporter::placeNode(size_t index, const Matrix4& world) {
    const tinygltf::Node& node = model_.nodes[index];
    std::string ptr = pointer("nodes", index);
    if (node.camera >= 0) {
        if (size_t(node.camera) >= model_.cameras.size())
            fail(file_, "camera " + std::to_string(node.camera) + " does not exist",
                 ptr + "/camera");
        cameras_.push_back({size_t(node.camera), index, world});
    }
    if (auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end()) {
        std::string at = ptr + "/extensions/KHR_lights_punctual/light";
        const tinygltf::Value& l = ext->second.Get("light");
        if (!l.IsInt() || l.GetNumberAsInt() < 0 ||
            size_t(l.GetNumberAsInt()) >= model_.lights.size())
            fail(file_,
                 "must name one of the file's " + std::to_string(model_.lights.size()) + " lights",
                 at);
        size_t light = size_t(l.GetNumberAsInt());
        builder_.addLight(gltf::lightDesc(model_, light, world, index, file_));
        if (model_.lights[light].range > 0)
            ranged_.insert(
                quotedName(model_.lights[light].name,
                           "/extensions/KHR_lights_punctual/lights/" + std::to_string(light)));
        ++lights_;
    }
    if (node.mesh < 0) return;
    if (size_t(node.mesh) >= model_.meshes.size())
        fail(file_, "mesh " + std::to_string(node.mesh) + " does not exist", ptr + "/mesh");
    std::vector<Matrix4> placements = instances(node, index, world);
    const std::vector<Primitive>& prims = mesh(size_t(node.mesh));
    std::string name = node.name.empty() ? ptr : node.name;
    for (const Matrix4& m : placements) {
        if (!finite(m)) fail(file_, "an instance's world transform is not finite", ptr);
        Transform t;
        try {
            t = Transform(m);
        } catch (const std::domain_error&) {
            // Scaling by zero is how glTF files hide a node.
            ++singularPlacements_;
            continue;
        }
        if (!fitsFloat(t))
            fail(file_, "the node's world transform is out of single-precision range", ptr);
        for (const Primitive& p : prims) {
            builder_.placeShape(p.asset, t, p.material, loc_, name, loc_);
            for (int corner = 0; corner < 8; ++corner)
                bounds_.extend(t.point(Vec3d{corner & 1 ? p.bounds.upper.x : p.bounds.lower.x,
                                             corner & 2 ? p.bounds.upper.y : p.bounds.lower.y,
                                             corner & 4 ? p.bounds.upper.z : p.bounds.lower.z}));
        }
    }
}

const std::vector<GltfImporter::Primitive>& GltfImporter::mesh(size_t index) {
    if (auto it = meshes_.find(index); it != meshes_.end()) return it->second;
    std::vector<Primitive> prims;
    for (size_t p = 0; p < model_.meshes[index].primitives.size(); ++p)
        if (std::optional<Primitive> prim = primitive(index, p)) prims.push_back(std::move(*prim));
    return meshes_[index] = std::move(prims);
}

std::optional<GltfImporter::Primitive> GltfImporter::primitive(size_t meshIndex, size_t primIndex) {
    std::optional<gltf::PrimitiveShape> shape =
        gltf::describePrimitive(model_, meshIndex, primIndex, *reader_, file_, loc_, notes_);
    if (!shape) return std::nullopt;
    const tinygltf::Primitive& prim = model_.meshes[meshIndex].primitives[primIndex];
    const std::string ptr =
        pointer("meshes", meshIndex) + "/primitives/" + std::to_string(primIndex);
    Primitive out;
    out.bounds = shape->bounds;
    out.asset = builder_.addShape(std::move(shape->desc));
    out.material = material(prim.material, ptr + "/material");
    if (!shape->secondUvSet && !shape->subdivision && prim.material >= 0)
        if (std::optional<std::string> slot =
                textures_->secondSetUse(pointer("materials", size_t(prim.material))))
            fail(file_, "the primitive has no TEXCOORD_1, which its material's " + *slot + " uses",
                 ptr + "/attributes");
    return out;
}

// The builder's name for glTF material `index` (its JSON pointer, which is unique), created on
// first use; -1 is glTF's default material.
std::string GltfImporter::material(int index, const std::string& from) {
    if (auto it = materials_.find(index); it != materials_.end()) return it->second;
    if (index >= 0 && size_t(index) >= model_.materials.size())
        fail(file_, "material " + std::to_string(index) + " does not exist", from);
    std::string name = index < 0 ? "gltf default material" : pointer("materials", size_t(index));
    // Placed into another scene, the file's names must not meet another file's; the same file
    // placed twice shares its materials.
    if (worldFromFile_) {
        name = file_ + "#" + name;
        if (builder_.hasMaterial(name)) return materials_[index] = name;
    }
    ObjectDesc desc = index < 0 ? gltf::defaultMaterialDesc(file_)
                                : gltf::materialDesc(model_, size_t(index), file_, *textures_);
    if (builder_.overrides().oneSidedEmission)
        desc.params.add("two_sided_emission", desc.loc, ParamValue::ofBool(false, desc.loc));
    builder_.addMaterial(name, loc_, std::move(desc));
    return materials_[index] = name;
}

// The camera the command line names (an index into the file's cameras, or a camera's or node's
// name), else the first one the walk placed, else one that frames the scene's bounds.
void GltfImporter::chooseCamera() {
    const std::optional<std::string>& choice = builder_.cameraChoice();
    const PlacedCamera* chosen = cameras_.empty() ? nullptr : &cameras_.front();
    if (choice) {
        chosen = nullptr;
        bool isIndex = !choice->empty() && std::all_of(choice->begin(), choice->end(),
                                                       [](char c) { return c >= '0' && c <= '9'; });
        for (const PlacedCamera& c : cameras_) {
            bool match = isIndex ? std::to_string(c.camera) == *choice
                                 : model_.cameras[c.camera].name == *choice ||
                                       model_.nodes[c.node].name == *choice;
            if (match) {
                chosen = &c;
                break;
            }
        }
        if (!chosen) {
            std::string known;
            for (const PlacedCamera& c : cameras_)
                known += (known.empty() ? "" : ", ") + std::to_string(c.camera) +
                         (model_.cameras[c.camera].name.empty()
                              ? ""
                              : " '" + model_.cameras[c.camera].name + "'");
            throwError(FileLoc{"<command line --camera>"},
                       "no camera '" + *choice + "' is placed in " + file_ +
                           " (placed: " + (known.empty() ? std::string("none") : known) + ")");
        }
    }
    if (chosen) {
        gltf::CameraDesc cam =
            gltf::cameraDesc(model_, chosen->camera, chosen->world, chosen->node, file_);
        builder_.setCamera(std::move(cam.desc));
        // The default resolution keeps 480 rows and follows the camera's aspect ratio.
        aspect_ = cam.aspect;
        return;
    }
    // No camera: look at the bounds' centre from glTF's front (+Z), 30 degrees above the
    // horizon, far enough that the bounding sphere fits the vertical field of view (the
    // narrower one at the default 4:3).
    constexpr double kElevationDegrees = 30;
    Vec3d centre = (bounds_.lower + bounds_.upper) * 0.5;
    double radius = length(bounds_.upper - bounds_.lower) / 2;
    if (!(radius > 0)) radius = 1;  // a point-sized scene has no size to frame: a unit one
    double elevation = kElevationDegrees * kPiD / 180;
    Vec3d towardsEye{0, std::sin(elevation), std::cos(elevation)};
    double distance = radius / std::sin(gltf::kDefaultFovDegrees * kPiD / 360);
    Vec3d eye = centre + towardsEye * distance;
    if (!(maxComponent(abs(eye)) <= double(std::numeric_limits<float>::max())))
        throwError(loc_,
                   "the scene's bounds are too large for a default camera: give the file "
                   "a camera");
    builder_.setCamera(gltf::lookAtCamera(eye, centre, gltf::kDefaultFovDegrees, file_));
}

void GltfImporter::run() {
    gltf::LoadOptions options;
    options.allowExternalFiles = builder_.overrides().allowExternalFiles;
    options.warn = [this](const std::string& w) { warn(w); };
    model_ = gltf::load(file_, options);
    reader_.emplace(model_, file_);
    textures_.emplace(model_, file_);
    warnUnsupported();

    for (const auto& [node, ptr] : roots()) visit(node, ptr);
    // Warnings die with an error, so the error says what was skipped.
    if (bounds_.empty())
        throwError(loc_, "nothing to render: no node of the scene places a TRIANGLES primitive" +
                             (notes_.skippedModes.empty() ? std::string()
                                                          : " (skipped: primitives of mode " +
                                                                joined(notes_.skippedModes) + ")") +
                             (singularPlacements_ == 0
                                  ? std::string()
                                  : " (skipped: " + std::to_string(singularPlacements_) +
                                        " zero-scale placement(s))"));

    if (!notes_.skippedModes.empty())
        warn("primitives of mode " + joined(notes_.skippedModes) +
             " skipped: only TRIANGLES are rendered");
    if (notes_.withoutPositions > 0)
        warn(std::to_string(notes_.withoutPositions) + " primitive(s) without POSITION skipped");
    if (!notes_.morphed.empty())
        warn("morph targets not applied, rendering the base shape: " + joined(notes_.morphed));
    if (!notes_.subdivisionsDropping.empty())
        warn(
            "subdivision surfaces carry neither vertex colours nor a second uv set (textures on "
            "TEXCOORD_1 use TEXCOORD_0): not applied on " +
            joined(notes_.subdivisionsDropping));
    if (!ranged_.empty())
        warn("light range not applied, the lights fall off as 1/d^2 without a cutoff: " +
             joined(ranged_));
    if (singularPlacements_ > 0)
        warn(std::to_string(singularPlacements_) +
             " placement(s) with a singular (zero-scale) transform skipped");

    if (worldFromFile_) return;  // the host scene has its own camera, lights and integrator
    chooseCamera();
    // A path-traced image needs more than one sample: 64 per pixel unless --spp says otherwise.
    // The default resolution keeps 480 rows and follows the camera's aspect ratio.
    ParamSet render;
    render.add("spp", loc_, ParamValue::ofNumber(gltf::kDefaultSpp, loc_));
    if (aspect_) {
        constexpr double kRows = 480, kMaxColumns = 65536;
        double columns = std::clamp(std::round(kRows * *aspect_), 1.0, kMaxColumns);
        const double res[] = {columns, kRows};
        render.add("resolution", loc_, ParamValue::ofNumbers(res, loc_));
    }
    builder_.setRenderParams(render, loc_);
    // Without lights of its own a model is lit by a uniform white environment of radiance 1, as
    // glTF viewers light it by default (unless --no-default-environment), and rendered by the path
    // tracer, which every material and the environment light need.
    if (lights_ == 0 && builder_.overrides().defaultEnvironment) {
        ObjectDesc env;
        env.type = "environment";
        env.loc = env.typeLoc = loc_;
        builder_.addLight(std::move(env));
    }
    ObjectDesc integrator;
    integrator.type = "path";
    integrator.loc = integrator.typeLoc = loc_;
    builder_.setIntegrator(std::move(integrator));
}

}  // namespace

void importGltfScene(const std::string& path, SceneBuilder& builder) {
    GltfImporter(path, builder).run();
}

void placeGltfFile(const std::string& path, const Transform& worldFromFile, SceneBuilder& builder) {
    GltfImporter(path, builder, worldFromFile.matrix()).run();
}

}  // namespace glint
