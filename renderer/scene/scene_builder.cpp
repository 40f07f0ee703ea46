// SPDX-License-Identifier: Apache-2.0
#include "scene/scene_builder.h"

#include "scene/area_light.h"
#include "scene/bounds3d.h"
#include "scene/shape_area_light.h"

#include <glint/camera.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace glint {

namespace {

constexpr ParamSpec kSceneParams[] = {
    {"background", ParamType::Colour, "[0, 0, 0]", "radiance of rays that leave the scene"},
    {"ambient_light", ParamType::Colour, "[1, 1, 1]",
     "global ambient light, scales every finish's ambient term (POV-Ray ambient_light)"},
};

constexpr ParamSpec kRenderParams[] = {
    {"resolution", ParamType::IntArray, "[640, 480]", "image width and height in pixels"},
    {"spp", ParamType::Int, "1", "samples per pixel (stratified; 1 traces the pixel centre)"},
    {"noise_target", ParamType::Float, "0",
     "adaptive sampling (0: off): a pixel stops once the relative standard error of its "
     "luminance, sqrt(variance / n) / sqrt(mean^2 + 0.01), is below this"},
    {"min_spp", ParamType::Int, "16",
     "with noise_target: the samples every pixel takes first, and the batch between checks"},
    {"seed", ParamType::Int, "0", "seed of the per-pixel random sequences"},
    {"filter", ParamType::String, "\"box\"", "pixel filter: box or gaussian"},
    {"gaussian_sigma", ParamType::Float, "0.5",
     "standard deviation of the gaussian filter in pixels (support 4 sigma)"},
    {"tile_size", ParamType::Int, "16",
     "edge of the square tiles scheduled on threads (with a gaussian filter, rounded up to "
     "its blocks of at least 16 pixels)"},
    {"threads", ParamType::Int, "0", "render threads; 0 uses every core"},
    {"output", ParamType::Path, "\"\"", "image written when the command line names none"},
    {"sampler", ParamType::String, "\"independent\"",
     "independent (PCG32 per pixel, stratified pixel positions) or sobol (padded Owen-scrambled "
     "Sobol)"},
    {"render_space", ParamType::String, "\"camera\"",
     "camera: render space is centred on the camera (precision far from the origin); world"},
    {"texture_cache_mb", ParamType::Int, "1024",
     "memory OpenImageIO's shared texture cache may hold, in MiB, at most a quarter of "
     "--max-memory (tiles beyond are re-read)"},
};

// What a section left out of the scene stands for: an object with nothing but a type.
ObjectDesc typeOnly(const std::string& type, const FileLoc& loc) {
    ObjectDesc desc;
    desc.type = type;
    desc.loc = desc.typeLoc = loc;
    return desc;
}

}  // namespace

SceneBuilder::SceneBuilder(const PluginHost& host, std::string sceneFile, SceneOverrides overrides)
    : host_(host), overrides_(std::move(overrides)) {
    scene_.file = std::move(sceneFile);
}

void SceneBuilder::setGlintFromWorld(const Transform& glintFromWorld) {
    glintFromWorld_ = glintFromWorld;
}

ParamBuildOptions SceneBuilder::options(const Transform& renderFromWorld,
                                        const Vec3d& pivot) const {
    return {[this](const std::string& name, const FileLoc& loc) -> Object* {
                return const_cast<Material*>(material(name, loc));
            },
            [this](const ObjectDesc& desc) { return createChild(desc); },
            [this](const ObjectDesc& desc) { return createTexture(desc); }, renderFromWorld, pivot};
}

// Textures are made in render space too: solid textures read positions from the hit.
const Texture* SceneBuilder::createTexture(const ObjectDesc& desc) const {
    textures_.push_back(createAs<Texture>(Kind::Texture, desc, renderFromWorld_));
    return textures_.back().get();
}

template <typename T>
std::unique_ptr<T> SceneBuilder::createAs(Kind kind, const ObjectDesc& desc,
                                          const Transform& renderFromWorld,
                                          const Vec3d& pivot) const {
    std::unique_ptr<Object> obj = host_.create(kind, desc, options(renderFromWorld, pivot));
    if (!dynamic_cast<T*>(obj.get()))
        throwError(desc.loc, std::string("plugin type does not implement the ") + kindName(kind) +
                                 " interface");
    return std::unique_ptr<T>(dynamic_cast<T*>(obj.release()));
}

void SceneBuilder::setSceneParams(const ParamSet& params, const FileLoc& loc) {
    ParamDict top = buildParams(params, loc, "scene", kSceneParams, {});
    scene_.background = top.getColour("background");
    scene_.ambientLight = top.getColour("ambient_light");
    reportUnread(top, "scene");
}

void SceneBuilder::setRenderParams(const ParamSet& params, const FileLoc& loc) {
    ParamDict p = buildParams(params, loc, "render", kRenderParams, {});
    RenderSettings& s = scene_.render;
    std::vector<int> res = p.getInts("resolution");
    if (res.size() != 2 || res[0] <= 0 || res[1] <= 0 || res[0] > 65536 || res[1] > 65536)
        p.error("resolution", "needs [width, height], each from 1 to 65536");
    s.width = res[0];
    s.height = res[1];
    s.spp = p.getInt("spp");
    if (s.spp < 1 || s.spp > 1 << 20) p.error("spp", "must be from 1 to 1048576");
    s.noiseTarget = p.getFloat("noise_target");
    if (!(s.noiseTarget >= 0) || !std::isfinite(s.noiseTarget))
        p.error("noise_target", "must be 0 (off) or a positive relative error");
    s.minSpp = p.getInt("min_spp");
    if (s.minSpp < 1 || s.minSpp > 1 << 20) p.error("min_spp", "must be from 1 to 1048576");
    int seed = p.getInt("seed");
    if (seed < 0) p.error("seed", "must not be negative");
    s.seed = uint64_t(seed);
    std::string filter = p.getString("filter");
    if (filter == "box")
        s.filter = PixelFilter::Box;
    else if (filter == "gaussian")
        s.filter = PixelFilter::Gaussian;
    else
        p.error("filter", "must be \"box\" or \"gaussian\", not \"" + filter + "\"");
    s.gaussianSigma = p.getFloat("gaussian_sigma");
    // Below a thousandth of a pixel the filter is a point and its weights underflow.
    // Above 4 pixels the render loop's splatting blocks (render/pixel_filter.h) grow large.
    if (!(s.gaussianSigma >= 1e-3f) || s.gaussianSigma > 4)
        p.error("gaussian_sigma", "must be from 0.001 to 4 pixels");
    s.tileSize = p.getInt("tile_size");
    if (s.tileSize < 1 || s.tileSize > 4096) p.error("tile_size", "must be from 1 to 4096");
    s.threads = p.getInt("threads");
    if (s.threads < 0) p.error("threads", "must not be negative");
    scene_.outputFile = p.getPath("output");
    std::string sampler = p.getString("sampler");
    if (sampler == "independent")
        s.sampler = SamplerType::Independent;
    else if (sampler == "sobol")
        s.sampler = SamplerType::Sobol;
    else
        p.error("sampler", "must be \"independent\" or \"sobol\", not \"" + sampler + "\"");
    s.textureCacheMb = p.getInt("texture_cache_mb");
    if (s.textureCacheMb < 1 || s.textureCacheMb > 1 << 20)
        p.error("texture_cache_mb", "must be from 1 to 1048576");
    std::string space = p.getString("render_space");
    if (space == "camera")
        s.renderSpace = RenderSpace::Camera;
    else if (space == "world")
        s.renderSpace = RenderSpace::World;
    else
        p.error("render_space", "must be \"camera\" or \"world\", not \"" + space + "\"");
    reportUnread(p, "render");
}

void SceneBuilder::warn(const FileLoc& loc, const std::string& message) {
    scene_.warnings.push_back(loc.toString() + ": warning: " + message);
}

bool SceneBuilder::hasMaterial(const std::string& name) const {
    for (const auto& [n, d] : materials_)
        if (n == name) return true;
    return false;
}

void SceneBuilder::addMaterial(const std::string& name, const FileLoc& nameLoc, ObjectDesc desc) {
    for (const auto& [n, d] : materials_)
        if (n == name) throwError(nameLoc, "material '" + name + "' is defined twice");
    materials_.emplace_back(name, std::move(desc));
}

const Material* SceneBuilder::material(const std::string& name, const FileLoc& loc) const {
    auto it = scene_.namedMaterials.find(name);
    if (it == scene_.namedMaterials.end()) {
        std::string known;
        for (const auto& [n, m] : scene_.namedMaterials) known += (known.empty() ? "" : ", ") + n;
        throwError(loc, "no material named '" + name +
                            "' (defined: " + (known.empty() ? std::string("none") : known) + ")");
    }
    return it->second;
}

size_t SceneBuilder::addShape(ObjectDesc desc) {
    bool fromFile = false;
    for (const Param& p : desc.params.items())
        if (p.name == "file" && p.value.isString() && !p.value.string.empty()) fromFile = true;
    if (fromFile)
        for (size_t i = 0; i < assets_.size(); ++i)
            if (assets_[i].fromFile && assets_[i].desc.type == desc.type &&
                sameParams(assets_[i].desc.params, desc.params))
                return i;
    assets_.push_back({std::move(desc), fromFile, {}});
    return assets_.size() - 1;
}

void SceneBuilder::placeShape(size_t asset, const Transform& worldFromObject, std::string material,
                              const FileLoc& materialLoc, std::string name, const FileLoc& loc) {
    assets_[asset].placements.push_back(
        {worldFromObject, std::move(material), std::move(name), materialLoc, loc});
}

void SceneBuilder::castNoShadows(size_t asset) {
    assets_.at(asset).placements.back().castsShadows = false;
}

namespace {

// Whether the builder can move the shape's object space: it is written by Point parameters
// (which are handed over relative to the pivot) or by nested shapes (whose placements absorb it).
bool movable(const ObjectDesc& desc, const PluginHost& host) {
    const RegisteredType* type = host.find(desc.type);
    if (!type) return false;
    for (const ParamSpec& spec : type->params)
        if ((spec.type == ParamType::Point || spec.type == ParamType::ShapeArray) &&
            desc.params.find(spec.name))
            return true;
    return false;
}

}  // namespace

std::unique_ptr<Shape> SceneBuilder::createShape(const ObjectDesc& desc, const Vec3d& pivot) const {
    Vec3d saved = parentPivot_;
    parentPivot_ = pivot;
    try {
        auto shape = createAs<Shape>(Kind::Shape, desc, {}, pivot);
        parentPivot_ = saved;
        return shape;
    } catch (...) {
        parentPivot_ = saved;
        throw;
    }
}

// A CSG operand: a shape with its own transform but no material or placements (the CSG object
// has one material and is placed as a whole). When the enclosing shape was moved to a pivot,
// the operand moves with it: to the same point in its own space if it can, otherwise its
// placement absorbs the parent's move.
ChildShape SceneBuilder::createChild(const ObjectDesc& desc) const {
    ObjectDesc own = desc;
    own.params = {};
    ChildShape child;
    for (const Param& p : desc.params.items()) {
        if (p.name == "material" || p.name == "instances" || p.name == "name")
            throwError(p.value.loc, "a nested shape cannot have \"" + p.name +
                                        "\": the enclosing shape's applies");
        if (p.name == "transform")
            child.parentFromChild = transformFromValue(p.value);
        else
            own.params.add(p.name, p.nameLoc, p.value);
    }
    Vec3d parentPivot = parentPivot_;
    Vec3d pivot;
    if (parentPivot != Vec3d{} && movable(own, host_))
        pivot = child.parentFromChild.inverse().point(parentPivot);
    if (parentPivot != Vec3d{} || pivot != Vec3d{})
        child.parentFromChild = Transform::translate(-parentPivot) * child.parentFromChild *
                                Transform::translate(pivot);
    child.childFromParent = child.parentFromChild.inverse();
    child.identity = child.parentFromChild.isIdentity();
    child.loc = desc.loc;
    child.typeName = desc.type;
    child.shape = std::shared_ptr<Shape>(createShape(own, pivot));
    // Embree intersects native spheres itself, at the top level: inside CSG it cannot.
    if (child.shape->nativeGeometry().type == NativeGeometry::Type::SpherePoints) {
        const Param* method = desc.params.find("method");
        throwError(method ? method->value.loc : desc.loc,
                   "a nested shape cannot use Embree's native spheres (\"method\": "
                   "\"embree\"): CSG intersects its operands itself");
    }
    if (child.shape->nativeGeometry().type == NativeGeometry::Type::Triangles)
        throwError(desc.loc, "shape '" + child.typeName +
                                 "' is a triangle mesh, not an analytic solid: it cannot be "
                                 "nested here");
    if (child.shape->nativeGeometry().type == NativeGeometry::Type::Subdivision)
        throwError(desc.loc, "shape '" + child.typeName +
                                 "' is a subdivision surface, not an analytic solid: it cannot "
                                 "be nested here");
    return child;
}

namespace {

// The box of the Point values `desc` gives (empty when it gives none or they are malformed:
// the shape's own checks report that).
Bounds3d givenPoints(const ObjectDesc& desc, const PluginHost& host) {
    Bounds3d box;
    const RegisteredType* type = host.find(desc.type);
    if (!type) return box;
    for (const ParamSpec& spec : type->params) {
        const Param* p = spec.type == ParamType::Point ? desc.params.find(spec.name) : nullptr;
        if (!p || !p->value.isArray() || p->value.size() != 3) continue;
        Vec3d v;
        for (int i = 0; i < 3; ++i) v[i] = p->value.element(size_t(i)).number;
        if (std::isfinite(v.x + v.y + v.z)) box.extend(v);
    }
    return box;
}

Vec3d nearestPoint(const Bounds3d& box, const Vec3d& p) {
    return {std::clamp(p.x, box.lower.x, box.upper.x), std::clamp(p.y, box.lower.y, box.upper.y),
            std::clamp(p.z, box.lower.z, box.upper.z)};
}

}  // namespace

// In camera render space a shape whose bounds lie away from its own origin (a sphere written at
// 1e4 by its centre) is moved to the point of its bounds nearest the camera, the render-space
// origin, so that its coordinates are small where rays meet it. A shape whose bounds contain its
// origin (a box around it, a sphere of radius 1e6 under the camera) is already as well placed as
// its size allows and stays. The first placement decides for an asset placed several times.
std::unique_ptr<Shape> SceneBuilder::createPlacedShape(const Asset& asset,
                                                       const Transform& renderFromObject,
                                                       Vec3d* pivot) const {
    *pivot = {};
    if (scene_.render.renderSpace != RenderSpace::Camera || !movable(asset.desc, host_))
        return createShape(asset.desc, {});
    Vec3d eye = renderFromObject.inverse().point(Vec3d{});
    // A first guess from the written positions, so that a shape whose corners are 1e-4 apart at
    // 1e4 (equal in float) can be created at all.
    Bounds3d written = givenPoints(asset.desc, host_);
    Vec3d guess =
        written.empty() || written.contains(Vec3d{}) ? Vec3d{} : nearestPoint(written, eye);
    std::unique_ptr<Shape> shape = createShape(asset.desc, guess);
    if (!shape->bounded()) return guess == Vec3d{} ? std::move(shape) : createShape(asset.desc, {});
    Bounds3d bounds;
    for (uint32_t prim = 0; prim < shape->primitiveCount(); ++prim) {
        Bounds3f b = shape->bounds(prim);
        if (b.empty()) continue;
        bounds.extend(Vec3d(b.lower) + guess);
        bounds.extend(Vec3d(b.upper) + guess);
    }
    Vec3d chosen = bounds.empty() || bounds.contains(Vec3d{}) ? Vec3d{} : nearestPoint(bounds, eye);
    if (!std::isfinite(chosen.x + chosen.y + chosen.z)) chosen = {};
    *pivot = chosen;
    return chosen == guess ? std::move(shape) : createShape(asset.desc, chosen);
}

SceneDescription SceneBuilder::finish() {
    RenderSettings& s = scene_.render;
    const SceneOverrides& o = overrides_;
    if (o.spp) s.spp = *o.spp;
    if (o.width) s.width = *o.width;
    if (o.height) s.height = *o.height;
    if (o.seed) s.seed = *o.seed;
    if (o.threads) s.threads = *o.threads;
    if (o.renderSpace) s.renderSpace = *o.renderSpace;

    FileLoc sceneLoc{scene_.file};
    if (o.camera && !cameraChoiceRead_)
        throwError(FileLoc{"<command line --camera>"},
                   "this scene's format has one camera: --camera applies to glTF files");
    if (!camera_) throwError(sceneLoc, "the scene has no \"camera\"");
    if (assets_.empty()) throwError(sceneLoc, "the scene has no shapes");

    // Render space is centred on the camera's eye so that what the camera sees is near the
    // origin, where floats are dense. The eye is where the camera's central ray starts.
    Transform renderFromWorld = glintFromWorld_;
    if (s.renderSpace == RenderSpace::Camera) {
        auto probe = createAs<Camera>(Kind::Camera, *camera_, glintFromWorld_);
        Ray centre =
            probe->generateRay({0.5f * float(s.width), 0.5f * float(s.height)}, s.width, s.height);
        Vec3d eye(centre.o);
        if (std::isfinite(eye.x + eye.y + eye.z) && eye != Vec3d{})
            renderFromWorld = Transform::translate(-eye) * glintFromWorld_;
    }
    scene_.renderFromWorld = renderFromWorld;
    renderFromWorld_ = renderFromWorld;
    for (const auto& [name, desc] : materials_) {
        auto mat = createAs<Material>(Kind::Material, desc, renderFromWorld);
        scene_.namedMaterials[name] = mat.get();
        scene_.materials.push_back(std::move(mat));
    }
    scene_.camera = createAs<Camera>(Kind::Camera, *camera_, renderFromWorld);
    for (const ObjectDesc& l : lights_)
        scene_.lights.push_back(createAs<Light>(Kind::Light, l, renderFromWorld));

    ObjectDesc integrator = integrator_ ? *integrator_ : typeOnly("whitted", sceneLoc);
    // Another integrator than the scene's gets its own defaults: the scene's parameters belong
    // to the scene's type.
    if (o.integrator && integrator.type != *o.integrator)
        integrator = typeOnly(*o.integrator, FileLoc{"<command line --integrator>"});
    scene_.integratorType = integrator.type;
    scene_.integrator = createAs<Integrator>(Kind::Integrator, integrator);

    ObjectDesc output = output_ ? *output_ : typeOnly("oiio", sceneLoc);
    scene_.outputType = output.type;
    scene_.output = createAs<Output>(Kind::Output, output);

    for (const Asset& asset : assets_) {
        ShapeRecord rec;
        rec.loc = asset.desc.loc;
        rec.typeName = asset.desc.type;
        for (const Placement& p : asset.placements) {
            ShapePlacement placement;
            placement.renderFromObject = renderFromWorld * p.worldFromObject;
            if (!p.material.empty()) {
                placement.material = material(p.material, p.materialLoc);
            } else {
                // Shapes without a material get the classic finish's defaults: one shared object.
                if (!defaultMaterial_) {
                    auto mat = createAs<Material>(Kind::Material, typeOnly("classic", p.loc));
                    defaultMaterial_ = mat.get();
                    scene_.materials.push_back(std::move(mat));
                }
                placement.material = defaultMaterial_;
            }
            placement.name = p.name;
            placement.loc = p.loc;
            placement.castsShadows = p.castsShadows;
            rec.placements.push_back(std::move(placement));
        }
        Vec3d pivot;
        rec.shape = createPlacedShape(asset, rec.placements.front().renderFromObject, &pivot);
        if (pivot != Vec3d{})
            for (ShapePlacement& p : rec.placements)
                p.renderFromObject = p.renderFromObject * Transform::translate(pivot);
        scene_.shapes.push_back(std::move(rec));
    }
    for (auto& texture : textures_) scene_.textures.push_back(std::move(texture));
    // Emissive triangle meshes and emissive shapes that sample themselves become area lights,
    // one per placement, after every placement's final render-space transform is known.
    for (ShapeRecord& rec : scene_.shapes) {
        NativeGeometry native = rec.shape->nativeGeometry();
        for (ShapePlacement& p : rec.placements) {
            if (!p.material || !p.material->isEmissive()) continue;
            std::unique_ptr<Light> light;
            if (native.type == NativeGeometry::Type::Triangles) {
                auto mesh =
                    std::make_unique<MeshAreaLight>(*native.mesh, p.renderFromObject, *p.material);
                if (mesh->area() > 0) light = std::move(mesh);
            } else if (auto shape =
                           ShapeAreaLight::make(*rec.shape, p.renderFromObject, *p.material)) {
                light = std::make_unique<ShapeAreaLight>(std::move(*shape));
            }
            if (!light) continue;
            p.light = light.get();
            scene_.lights.push_back(std::move(light));
        }
    }
    return std::move(scene_);
}

}  // namespace glint
