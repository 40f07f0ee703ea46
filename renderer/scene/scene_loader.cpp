// SPDX-License-Identifier: Apache-2.0
// Glint's JSON scene format. The top level holds the render settings and one list or object per
// kind of scene object; every object names its plugin type with "type".
#include "host/plugin_host.h"
#include "scene/json.h"
#include "scene/param_builder.h"
#include "scene/scene.h"

#include <array>
#include <filesystem>

namespace glint {

namespace {

constexpr ParamSpec kTopLevelParams[] = {
    {"background", ParamType::Colour, "[0, 0, 0]", "radiance of rays that leave the scene"},
    {"ambient_light", ParamType::Colour, "[1, 1, 1]",
     "global ambient light, scales every finish's ambient term (POV-Ray ambient_light)"},
};
constexpr std::array<std::string_view, 7> kTopLevelSections = {
    "render", "camera", "integrator", "output", "lights", "materials", "shapes"};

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
};

constexpr std::array<std::string_view, 1> kTypeKey = {"type"};
constexpr std::array<std::string_view, 2> kNamedKeys = {"type", "name"};
constexpr std::array<std::string_view, 2> kChildShapeKeys = {"type", "transform"};
constexpr std::array<std::string_view, 5> kShapeKeys = {"type", "name", "material", "transform",
                                                        "instances"};

// An object with nothing but a "type": what a section left out of the scene stands for.
json::Value typeOnly(const std::string& type, const FileLoc& loc) {
    json::Value obj;
    obj.type = json::Type::Object;
    obj.loc = loc;
    json::Value name;
    name.type = json::Type::String;
    name.string = type;
    name.loc = loc;
    obj.object.push_back({"type", loc, name});
    return obj;
}

std::string typeNameOf(const json::Value& v) {
    const json::Value* t = v.find("type");
    return t && t->isString() ? t->string : std::string();
}

class Loader {
  public:
    Loader(const PluginHost& host, std::string file, const SceneOverrides& overrides)
        : host_(host), overrides_(overrides) {
        scene_.file = std::move(file);
        baseDirectory_ = std::filesystem::absolute(scene_.file).parent_path().string();
    }

    SceneDescription load(const json::Value& root) {
        if (!root.isObject()) throwError(root.loc, "a scene file is a JSON object");
        ParamBuildOptions topOptions{kTopLevelSections, {}, baseDirectory_, {}};
        ParamDict top = buildParams(root, "scene", kTopLevelParams, topOptions);
        scene_.background = top.getColour("background");
        scene_.ambientLight = top.getColour("ambient_light");
        reportUnread(top, "scene");

        loadRender(root.find("render"), root.loc);
        loadMaterials(root.find("materials"));
        loadLights(root.find("lights"));
        loadCamera(root.find("camera"), root.loc);
        loadIntegrator(root.find("integrator"));
        loadOutput(root.find("output"));
        loadShapes(root.find("shapes"), root.loc);
        return std::move(scene_);
    }

  private:
    ParamBuildOptions options(std::span<const std::string_view> reserved) const {
        return {reserved,
                [this](const std::string& name, const FileLoc& loc) -> Object* {
                    return resolveMaterial(name, loc);
                },
                baseDirectory_, [this](const json::Value& v) { return createChild(v); }};
    }

    // A CSG operand: a shape with its own transform but no material or instances (the CSG
    // object has one material and is placed as a whole).
    ChildShape createChild(const json::Value& v) const {
        for (const char* key : {"material", "instances", "name"})
            if (const json::Value* k = v.find(key))
                throwError(k->loc, std::string("a nested shape cannot have \"") + key +
                                       "\": the enclosing shape's applies");
        ChildShape child;
        child.loc = v.loc;
        child.typeName = typeNameOf(v);
        child.shape = std::shared_ptr<Shape>(createAs<Shape>(Kind::Shape, v, kChildShapeKeys));
        // Embree intersects native spheres itself, at the top level: inside CSG it cannot.
        if (child.shape->nativeGeometry().type == NativeGeometry::Type::SpherePoints)
            throwError(v.find("method") ? v.find("method")->loc : v.loc,
                       "a nested shape cannot use Embree's native spheres (\"method\": "
                       "\"embree\"): CSG intersects its operands itself");
        if (child.shape->nativeGeometry().type == NativeGeometry::Type::Triangles)
            throwError(v.loc, "shape '" + child.typeName +
                                  "' is a triangle mesh, not an analytic solid: it cannot be "
                                  "nested here");
        if (const json::Value* t = v.find("transform")) {
            child.parentFromChild = parseTransform(*t);
            child.childFromParent = child.parentFromChild.inverse();
            child.identity = child.parentFromChild.isIdentity();
        }
        return child;
    }

    Object* resolveMaterial(const std::string& name, const FileLoc& loc) const {
        auto it = scene_.namedMaterials.find(name);
        if (it == scene_.namedMaterials.end()) {
            std::string known;
            for (const auto& [n, m] : scene_.namedMaterials)
                known += (known.empty() ? "" : ", ") + n;
            throwError(loc, "no material named '" + name + "' (defined: " +
                                (known.empty() ? std::string("none") : known) + ")");
        }
        return it->second;
    }

    template <typename T>
    std::unique_ptr<T> createAs(Kind kind, const json::Value& v,
                                std::span<const std::string_view> reserved) const {
        std::unique_ptr<Object> obj = host_.create(kind, v, options(reserved));
        T* typed = dynamic_cast<T*>(obj.get());
        if (!typed)
            throwError(v.loc, std::string("plugin type does not implement the ") + kindName(kind) +
                                  " interface");
        obj.release();
        return std::unique_ptr<T>(typed);
    }

    static const std::vector<json::Value>& listOf(const json::Value* v, const char* section) {
        static const std::vector<json::Value> empty;
        if (!v) return empty;
        if (!v->isArray()) throwError(v->loc, std::string("\"") + section + "\" must be an array");
        return v->array;
    }

    static std::string nameOf(const json::Value& v) {
        const json::Value* n = v.find("name");
        if (!n) return {};
        if (!n->isString() || n->string.empty())
            throwError(n->loc, "\"name\" must be a non-empty string");
        return n->string;
    }

    void loadRender(const json::Value* v, const FileLoc& rootLoc) {
        json::Value empty;
        empty.type = json::Type::Object;
        empty.loc = rootLoc;
        const json::Value& r = v ? *v : empty;
        ParamDict p = buildParams(r, "render", kRenderParams, options({}));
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
        reportUnread(p, "render");

        if (overrides_.spp) s.spp = *overrides_.spp;
        if (overrides_.width) s.width = *overrides_.width;
        if (overrides_.height) s.height = *overrides_.height;
        if (overrides_.seed) s.seed = *overrides_.seed;
        if (overrides_.threads) s.threads = *overrides_.threads;
    }

    void loadMaterials(const json::Value* v) {
        for (const json::Value& m : listOf(v, "materials")) {
            std::string name = nameOf(m);
            if (name.empty()) throwError(m.loc, "a material needs a \"name\" to be referred to");
            if (scene_.namedMaterials.count(name))
                throwError(m.find("name")->loc, "material '" + name + "' is defined twice");
            auto mat = createAs<Material>(Kind::Material, m, kNamedKeys);
            scene_.namedMaterials[name] = mat.get();
            scene_.materials.push_back(std::move(mat));
        }
    }

    void loadLights(const json::Value* v) {
        for (const json::Value& l : listOf(v, "lights"))
            scene_.lights.push_back(createAs<Light>(Kind::Light, l, kNamedKeys));
    }

    void loadCamera(const json::Value* v, const FileLoc& rootLoc) {
        if (!v) throwError(rootLoc, "the scene has no \"camera\"");
        scene_.camera = createAs<Camera>(Kind::Camera, *v, kTypeKey);
    }

    void loadIntegrator(const json::Value* v) {
        json::Value chosen = v ? *v : typeOnly("whitted", FileLoc{scene_.file});
        // Another integrator than the scene's gets its own defaults: the scene's parameters
        // belong to the scene's type.
        if (overrides_.integrator && typeNameOf(chosen) != *overrides_.integrator)
            chosen = typeOnly(*overrides_.integrator, FileLoc{"<command line --integrator>"});
        scene_.integratorType = typeNameOf(chosen);
        scene_.integrator = createAs<Integrator>(Kind::Integrator, chosen, kTypeKey);
    }

    void loadOutput(const json::Value* v) {
        const json::Value chosen = v ? *v : typeOnly("oiio", FileLoc{scene_.file});
        scene_.outputType = typeNameOf(chosen);
        scene_.output = createAs<Output>(Kind::Output, chosen, kTypeKey);
    }

    void loadShapes(const json::Value* v, const FileLoc& rootLoc) {
        const std::vector<json::Value>& list = listOf(v, "shapes");
        if (list.empty()) throwError(v ? v->loc : rootLoc, "the scene has no shapes");
        for (const json::Value& s : list) {
            ShapeRecord rec;
            rec.loc = s.loc;
            rec.name = nameOf(s);
            rec.typeName = typeNameOf(s);
            rec.shape = createAs<Shape>(Kind::Shape, s, kShapeKeys);
            if (const json::Value* m = s.find("material")) {
                if (!m->isString()) throwError(m->loc, "\"material\" must name a material");
                rec.material = static_cast<Material*>(resolveMaterial(m->string, m->loc));
            } else {
                rec.material = defaultMaterial(s.loc);
            }
            const json::Value* transform = s.find("transform");
            const json::Value* instances = s.find("instances");
            if (transform && instances)
                throwError(instances->loc,
                           "give either \"transform\" or \"instances\" (a list of transforms)");
            if (instances) {
                if (!instances->isArray() || instances->array.empty())
                    throwError(instances->loc,
                               "\"instances\" must be a non-empty list of transforms");
                for (const json::Value& t : instances->array)
                    rec.renderFromObject.push_back(parseTransform(t));
            } else {
                rec.renderFromObject.push_back(transform ? parseTransform(*transform)
                                                         : Transform{});
            }
            scene_.shapes.push_back(std::move(rec));
        }
    }

    // Shapes without a material get the classic finish's defaults: one shared object.
    const Material* defaultMaterial(const FileLoc& loc) {
        if (!defaultMaterial_) {
            auto mat = createAs<Material>(Kind::Material, typeOnly("classic", loc), kTypeKey);
            defaultMaterial_ = mat.get();
            scene_.materials.push_back(std::move(mat));
        }
        return defaultMaterial_;
    }

    const PluginHost& host_;
    const SceneOverrides& overrides_;
    SceneDescription scene_;
    std::string baseDirectory_;
    const Material* defaultMaterial_ = nullptr;
};

}  // namespace

SceneDescription loadSceneText(std::string_view text, const std::string& fileName,
                               const PluginHost& host, const SceneOverrides& overrides) {
    json::Value root = json::parse(text, fileName);
    return Loader(host, fileName, overrides).load(root);
}

SceneDescription loadScene(const std::string& path, const PluginHost& host,
                           const SceneOverrides& overrides) {
    json::Value root = json::parseFile(path);
    return Loader(host, path, overrides).load(root);
}

}  // namespace glint
