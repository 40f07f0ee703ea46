// SPDX-License-Identifier: Apache-2.0
#include "scene/scene_builder.h"

#include <glint/camera.h>

#include <cmath>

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
    {"seed", ParamType::Int, "0", "seed of the per-pixel random sequences"},
    {"filter", ParamType::String, "\"box\"", "pixel filter: box or gaussian"},
    {"gaussian_sigma", ParamType::Float, "0.5",
     "standard deviation of the gaussian filter in pixels (support 3 sigma)"},
    {"tile_size", ParamType::Int, "16", "edge of the square tiles scheduled on threads"},
    {"threads", ParamType::Int, "0", "render threads; 0 uses every core"},
    {"output", ParamType::Path, "\"\"", "image written when the command line names none"},
    {"render_space", ParamType::String, "\"camera\"",
     "camera: render space is centred on the camera (precision far from the origin); world"},
};

// What a section left out of the scene stands for: an object with nothing but a type.
ObjectDesc typeOnly(const std::string& type, const FileLoc& loc) {
    ObjectDesc desc;
    desc.type = type;
    desc.loc = desc.typeLoc = loc;
    return desc;
}

}  // namespace

SceneBuilder::SceneBuilder(const PluginHost& host, std::string sceneFile) : host_(host) {
    scene_.file = std::move(sceneFile);
}

void SceneBuilder::setGlintFromWorld(const Transform& glintFromWorld) {
    glintFromWorld_ = glintFromWorld;
}

ParamBuildOptions SceneBuilder::options(const Transform& renderFromWorld) const {
    return {[this](const std::string& name, const FileLoc& loc) -> Object* {
                return const_cast<Material*>(material(name, loc));
            },
            [this](const ObjectDesc& desc) { return createChild(desc); }, renderFromWorld};
}

template <typename T>
std::unique_ptr<T> SceneBuilder::createAs(Kind kind, const ObjectDesc& desc,
                                          const Transform& renderFromWorld) const {
    std::unique_ptr<Object> obj = host_.create(kind, desc, options(renderFromWorld));
    T* typed = dynamic_cast<T*>(obj.get());
    if (!typed)
        throwError(desc.loc, std::string("plugin type does not implement the ") + kindName(kind) +
                                 " interface");
    obj.release();
    return std::unique_ptr<T>(typed);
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
    if (!(s.gaussianSigma >= 1e-3f) || s.gaussianSigma > 16)
        p.error("gaussian_sigma", "must be from 0.001 to 16 pixels");
    s.tileSize = p.getInt("tile_size");
    if (s.tileSize < 1 || s.tileSize > 4096) p.error("tile_size", "must be from 1 to 4096");
    s.threads = p.getInt("threads");
    if (s.threads < 0) p.error("threads", "must not be negative");
    scene_.outputFile = p.getPath("output");
    std::string space = p.getString("render_space");
    if (space == "camera")
        s.renderSpace = RenderSpace::Camera;
    else if (space == "world")
        s.renderSpace = RenderSpace::World;
    else
        p.error("render_space", "must be \"camera\" or \"world\", not \"" + space + "\"");
    reportUnread(p, "render");
}

void SceneBuilder::addMaterial(const std::string& name, const FileLoc& nameLoc,
                               const ObjectDesc& desc) {
    if (scene_.namedMaterials.count(name))
        throwError(nameLoc, "material '" + name + "' is defined twice");
    auto mat = createAs<Material>(Kind::Material, desc);
    scene_.namedMaterials[name] = mat.get();
    scene_.materials.push_back(std::move(mat));
}

const Material* SceneBuilder::material(const std::string& name, const FileLoc& loc) const {
    auto it = scene_.namedMaterials.find(name);
    if (it == scene_.namedMaterials.end()) {
        std::string known;
        for (const auto& [n, m] : scene_.namedMaterials) known += (known.empty() ? "" : ", ") + n;
        throwError(loc, "no material named '" + name + "' (defined: " +
                            (known.empty() ? std::string("none") : known) + ")");
    }
    return it->second;
}

const Material* SceneBuilder::defaultMaterial(const FileLoc& loc) {
    if (!defaultMaterial_) {
        auto mat = createAs<Material>(Kind::Material, typeOnly("classic", loc));
        defaultMaterial_ = mat.get();
        scene_.materials.push_back(std::move(mat));
    }
    return defaultMaterial_;
}

// A CSG operand: a shape with its own transform but no material or placements (the CSG object
// has one material and is placed as a whole).
ChildShape SceneBuilder::createChild(const ObjectDesc& desc) const {
    ObjectDesc own = desc;
    own.params = {};
    ChildShape child;
    for (const Param& p : desc.params.items()) {
        if (p.name == "material" || p.name == "instances" || p.name == "name")
            throwError(p.value.loc, "a nested shape cannot have \"" + p.name +
                                        "\": the enclosing shape's applies");
        if (p.name == "transform") {
            child.parentFromChild = transformFromValue(p.value);
            child.childFromParent = child.parentFromChild.inverse();
            child.identity = child.parentFromChild.isIdentity();
        } else {
            own.params.add(p.name, p.nameLoc, p.value);
        }
    }
    child.loc = desc.loc;
    child.typeName = desc.type;
    child.shape = std::shared_ptr<Shape>(createAs<Shape>(Kind::Shape, own));
    // Embree intersects native spheres itself, at the top level: inside CSG it cannot.
    if (child.shape->nativeSphere()) {
        const Param* method = desc.params.find("method");
        throwError(method ? method->value.loc : desc.loc,
                   "a nested shape cannot use Embree's native spheres (\"method\": "
                   "\"embree\"): CSG intersects its operands itself");
    }
    if (child.shape->triangleMesh())
        throwError(desc.loc, "shape '" + child.typeName +
                                 "' is a triangle mesh, not an analytic solid: it cannot be "
                                 "nested here");
    return child;
}

size_t SceneBuilder::addShape(const ObjectDesc& desc) {
    bool fromFile = false;
    for (const Param& p : desc.params.items())
        if (p.name == "file" && p.value.isString() && !p.value.string.empty()) fromFile = true;
    if (fromFile)
        for (size_t i = 0; i < assetSources_.size(); ++i)
            if (assetSources_[i].type == desc.type &&
                sameParams(assetSources_[i].params, desc.params))
                return i;
    ShapeRecord rec;
    rec.loc = desc.loc;
    rec.typeName = desc.type;
    rec.shape = createAs<Shape>(Kind::Shape, desc);
    scene_.shapes.push_back(std::move(rec));
    assetSources_.push_back(fromFile ? desc : ObjectDesc{});
    worldFromObject_.emplace_back();
    return scene_.shapes.size() - 1;
}

void SceneBuilder::placeShape(size_t asset, const Transform& worldFromObject,
                              const Material* material, std::string name, const FileLoc& loc) {
    ShapePlacement placement;
    placement.material = material;
    placement.name = std::move(name);
    placement.loc = loc;
    scene_.shapes[asset].placements.push_back(std::move(placement));
    worldFromObject_[asset].push_back(worldFromObject);
}

SceneDescription SceneBuilder::finish(const SceneOverrides& overrides) {
    RenderSettings& s = scene_.render;
    if (overrides.spp) s.spp = *overrides.spp;
    if (overrides.width) s.width = *overrides.width;
    if (overrides.height) s.height = *overrides.height;
    if (overrides.seed) s.seed = *overrides.seed;
    if (overrides.threads) s.threads = *overrides.threads;
    if (overrides.renderSpace) s.renderSpace = *overrides.renderSpace;

    FileLoc sceneLoc{scene_.file};
    if (!camera_) throwError(sceneLoc, "the scene has no \"camera\"");
    if (scene_.shapes.empty()) throwError(sceneLoc, "the scene has no shapes");

    // Render space is centred on the camera's eye so that what the camera sees is near the
    // origin, where floats are dense. The eye is where the camera's central ray starts.
    Transform renderFromWorld = glintFromWorld_;
    if (s.renderSpace == RenderSpace::Camera) {
        auto probe = createAs<Camera>(Kind::Camera, *camera_, glintFromWorld_);
        Ray centre = probe->generateRay({0.5f * float(s.width), 0.5f * float(s.height)}, s.width,
                                        s.height);
        Vec3d eye(centre.o);
        if (std::isfinite(eye.x + eye.y + eye.z))
            renderFromWorld = Transform::translate(-eye) * glintFromWorld_;
    }
    scene_.renderFromWorld = renderFromWorld;
    scene_.camera = createAs<Camera>(Kind::Camera, *camera_, renderFromWorld);
    for (const ObjectDesc& l : lights_)
        scene_.lights.push_back(createAs<Light>(Kind::Light, l, renderFromWorld));

    ObjectDesc integrator = integrator_ ? *integrator_ : typeOnly("whitted", sceneLoc);
    // Another integrator than the scene's gets its own defaults: the scene's parameters belong
    // to the scene's type.
    if (overrides.integrator && integrator.type != *overrides.integrator)
        integrator = typeOnly(*overrides.integrator, FileLoc{"<command line --integrator>"});
    scene_.integratorType = integrator.type;
    scene_.integrator = createAs<Integrator>(Kind::Integrator, integrator);

    ObjectDesc output = output_ ? *output_ : typeOnly("oiio", sceneLoc);
    scene_.outputType = output.type;
    scene_.output = createAs<Output>(Kind::Output, output);

    for (size_t a = 0; a < scene_.shapes.size(); ++a) {
        ShapeRecord& rec = scene_.shapes[a];
        for (size_t i = 0; i < rec.placements.size(); ++i)
            rec.placements[i].renderFromObject = renderFromWorld * worldFromObject_[a][i];
    }
    return std::move(scene_);
}

}  // namespace glint
