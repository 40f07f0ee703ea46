// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_objects.h"

#include "scene/gltf_load.h"

#include <cmath>
#include <limits>

namespace glint::gltf {

namespace {

ObjectDesc object(const char* type, const std::string& file) {
    ObjectDesc d;
    d.type = type;
    d.loc = d.typeLoc = FileLoc{file};
    return d;
}

void add(ObjectDesc& d, const char* name, double v) {
    d.params.add(name, d.loc, ParamValue::ofNumber(v, d.loc));
}

void add(ObjectDesc& d, const char* name, const Vec3d& v) {
    const double xyz[] = {v.x, v.y, v.z};
    d.params.add(name, d.loc, ParamValue::ofNumbers(xyz, d.loc));
}

void addBool(ObjectDesc& d, const char* name, bool v) {
    d.params.add(name, d.loc, ParamValue::ofBool(v, d.loc));
}

// Where a node's local origin and axes land in the world.
Vec3d origin(const Matrix4& m) {
    return {m.m[0][3], m.m[1][3], m.m[2][3]};
}
Vec3d axis(const Matrix4& m, int i) {
    return {m.m[0][i], m.m[1][i], m.m[2][i]};
}

// glTF's metallic-roughness factors with the extensions Glint's pbr material reads; defaults are
// the spec's.
struct Factors {
    Vec3d baseColour{1, 1, 1};
    double alpha = 1, alphaCutoff = 0.5;
    std::string alphaMode = "opaque";
    double metallic = 1, roughness = 1;
    double ior = 1.5, transmission = 0;
    double specular = 1;
    Vec3d specularColour{1, 1, 1};
    Vec3d emissive{0, 0, 0};
    double emissiveStrength = 1;
    double clearcoat = 0, clearcoatRoughness = 0;
};

// glTF's metallic-roughness model is Glint's pbr material, factor for factor.
ObjectDesc pbrMaterial(const Factors& f, const std::string& file) {
    ObjectDesc d = object("pbr", file);
    add(d, "base_colour", f.baseColour);
    add(d, "metallic", f.metallic);
    add(d, "alpha", f.alpha);
    add(d, "alpha_cutoff", f.alphaCutoff);
    d.params.add("alpha_mode", d.loc, ParamValue::ofString(f.alphaMode, d.loc));
    add(d, "roughness", f.roughness);
    add(d, "ior", f.ior);
    add(d, "transmission", f.transmission);
    add(d, "specular", f.specular);
    add(d, "specular_colour", f.specularColour);
    add(d, "emissive", f.emissive);
    add(d, "emissive_strength", f.emissiveStrength);
    add(d, "clearcoat", f.clearcoat);
    add(d, "clearcoat_roughness", f.clearcoatRoughness);
    return d;
}

// A factor the spec bounds to [lo, hi]; outside it the pbr material's own check would fail
// without saying where.
double factor(double v, double lo, double hi, const std::string& file, const std::string& ptr) {
    if (!(v >= lo && v <= hi))
        fail(file,
             (hi == std::numeric_limits<double>::max()
                  ? "must be at least " + number(lo)
                  : "must be from " + number(lo) + " to " + number(hi)) +
                 ", not " + number(v),
             ptr);
    return v;
}

Vec3d colourFactor(const std::vector<double>& v, size_t size, double hi, const std::string& file,
                   const std::string& ptr) {
    if (v.size() != size)
        fail(file, "needs " + std::to_string(size) + " numbers, has " + std::to_string(v.size()),
             ptr);
    Vec3d c;
    for (int i = 0; i < 3; ++i)
        c[i] = factor(v[size_t(i)], 0, hi, file, ptr + "/" + std::to_string(i));
    return c;
}

// The number `key` of material extension `ext`, or `fallback` when either is absent.
double extensionNumber(const tinygltf::Material& m, const char* ext, const char* key,
                       double fallback, const std::string& file, const std::string& ptr) {
    auto it = m.extensions.find(ext);
    if (it == m.extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return fallback;
    const tinygltf::Value& v = it->second.Get(key);
    std::string at = ptr + "/extensions/" + ext + "/" + key;
    if (!v.IsNumber()) fail(file, "must be a number", at);
    return v.GetNumberAsDouble();
}

// A textureInfo inside a material extension, which tinygltf leaves as JSON (a normalTextureInfo
// has a scale besides).
struct ExtensionTexture {
    int index = -1, texCoord = 0;
    tinygltf::ExtensionMap extensions;
    double scale = 1;
};

// A non-negative integer that fits an int.
int indexIn(const tinygltf::Value& v, const std::string& file, const std::string& ptr) {
    double x = v.IsNumber() ? v.GetNumberAsDouble() : -1;
    if (!(x >= 0 && x <= std::numeric_limits<int>::max() && x == std::floor(x)))
        fail(file, "must be a non-negative integer", ptr);
    return int(x);
}

// The texture `key` of material extension `ext` (empty: index -1); `at` is its pointer.
ExtensionTexture extensionTexture(const tinygltf::Material& m, const char* ext, const char* key,
                                  const std::string& file, const std::string& at) {
    ExtensionTexture t;
    auto it = m.extensions.find(ext);
    if (it == m.extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return t;
    const tinygltf::Value& v = it->second.Get(key);
    if (!v.IsObject()) fail(file, "must be an object (a textureInfo)", at);
    if (!v.Has("index")) fail(file, "has no index", at);
    t.index = indexIn(v.Get("index"), file, at + "/index");
    if (v.Has("texCoord")) t.texCoord = indexIn(v.Get("texCoord"), file, at + "/texCoord");
    if (v.Has("scale")) {
        const tinygltf::Value& s = v.Get("scale");
        if (!s.IsNumber() || !std::isfinite(s.GetNumberAsDouble()))
            fail(file, "must be a finite number", at + "/scale");
        t.scale = s.GetNumberAsDouble();
    }
    if (v.Has("extensions")) {
        const tinygltf::Value& e = v.Get("extensions");
        if (!e.IsObject()) fail(file, "must be an object", at + "/extensions");
        for (const std::string& name : e.Keys()) t.extensions[name] = e.Get(name);
    }
    return t;
}

// The material extensions whose textures the pbr material applies.
bool texturesApplied(const std::string& extension) {
    return extension == "KHR_materials_clearcoat";
}

}  // namespace

ObjectDesc materialDesc(const tinygltf::Model& model, size_t index, const std::string& file,
                        TextureImporter& textures) {
    const tinygltf::Material& m = model.materials[index];
    std::string ptr = pointer("materials", index), pbr = ptr + "/pbrMetallicRoughness";
    constexpr double kUnbounded = std::numeric_limits<double>::max();
    Factors f;
    f.baseColour =
        colourFactor(m.pbrMetallicRoughness.baseColorFactor, 4, 1, file, pbr + "/baseColorFactor");
    f.metallic = factor(m.pbrMetallicRoughness.metallicFactor, 0, 1, file, pbr + "/metallicFactor");
    f.alpha =
        factor(m.pbrMetallicRoughness.baseColorFactor[3], 0, 1, file, pbr + "/baseColorFactor/3");
    if (m.alphaMode == "MASK" || m.alphaMode == "BLEND")
        f.alphaMode = m.alphaMode == "MASK" ? "mask" : "blend";
    else if (m.alphaMode != "OPAQUE" && !m.alphaMode.empty())
        fail(file, "alphaMode '" + m.alphaMode + "' is not OPAQUE, MASK or BLEND",
             ptr + "/alphaMode");
    f.alphaCutoff = factor(m.alphaCutoff, 0, 1, file, ptr + "/alphaCutoff");
    f.roughness =
        factor(m.pbrMetallicRoughness.roughnessFactor, 0, 1, file, pbr + "/roughnessFactor");
    f.emissive = colourFactor(m.emissiveFactor, 3, 1, file, ptr + "/emissiveFactor");
    auto ext = [&](const char* name, const char* key, double fallback, double lo, double hi) {
        return factor(extensionNumber(m, name, key, fallback, file, ptr), lo, hi, file,
                      ptr + "/extensions/" + name + "/" + key);
    };
    f.ior = ext("KHR_materials_ior", "ior", 1.5, 1, kUnbounded);
    f.transmission = ext("KHR_materials_transmission", "transmissionFactor", 0, 0, 1);
    f.specular = ext("KHR_materials_specular", "specularFactor", 1, 0, 1);
    if (auto it = m.extensions.find("KHR_materials_specular");
        it != m.extensions.end() && it->second.IsObject() &&
        it->second.Has("specularColorFactor")) {
        const tinygltf::Value& c = it->second.Get("specularColorFactor");
        std::string at = ptr + "/extensions/KHR_materials_specular/specularColorFactor";
        if (!c.IsArray() || c.ArrayLen() != 3) fail(file, "needs 3 numbers", at);
        for (int i = 0; i < 3; ++i) {
            const tinygltf::Value& x = c.Get(i);
            if (!x.IsNumber()) fail(file, "must be a number", at + "/" + std::to_string(i));
            f.specularColour[i] =
                factor(x.GetNumberAsDouble(), 0, kUnbounded, file, at + "/" + std::to_string(i));
        }
    }
    f.emissiveStrength =
        ext("KHR_materials_emissive_strength", "emissiveStrength", 1, 0, kUnbounded);
    f.clearcoat = ext("KHR_materials_clearcoat", "clearcoatFactor", 0, 0, 1);
    f.clearcoatRoughness = ext("KHR_materials_clearcoat", "clearcoatRoughnessFactor", 0, 0, 1);
    ObjectDesc d = pbrMaterial(f, file);
    auto slot = [&](const char* param, const auto& info, const char* colourSpace,
                    const std::string& slotPtr) {
        if (std::optional<ObjectDesc> t =
                textures.texture(info.index, info.texCoord, info.extensions, colourSpace, slotPtr))
            d.params.add(param, d.loc, ParamValue::ofObject(std::move(*t), d.loc));
    };
    // Colour textures are sRGB by the spec, data textures linear.
    slot("base_colour_texture", m.pbrMetallicRoughness.baseColorTexture, "sRGB",
         pbr + "/baseColorTexture");
    slot("metallic_roughness_texture", m.pbrMetallicRoughness.metallicRoughnessTexture, "raw",
         pbr + "/metallicRoughnessTexture");
    slot("emissive_texture", m.emissiveTexture, "sRGB", ptr + "/emissiveTexture");
    slot("normal_texture", m.normalTexture, "raw", ptr + "/normalTexture");
    if (m.normalTexture.index >= 0) {
        if (!std::isfinite(m.normalTexture.scale))
            fail(file, "must be finite", ptr + "/normalTexture/scale");
        add(d, "normal_scale", m.normalTexture.scale);
    }
    // The coat's textures are read, and their errors reported, whatever the factors.
    std::string coat = ptr + "/extensions/KHR_materials_clearcoat";
    auto coatSlot = [&](const char* param, const char* key) {
        ExtensionTexture t =
            extensionTexture(m, "KHR_materials_clearcoat", key, file, coat + "/" + key);
        slot(param, t, "raw", coat + "/" + key);
        return t;
    };
    coatSlot("clearcoat_texture", "clearcoatTexture");
    coatSlot("clearcoat_roughness_texture", "clearcoatRoughnessTexture");
    if (ExtensionTexture n = coatSlot("clearcoat_normal_texture", "clearcoatNormalTexture");
        n.index >= 0)
        add(d, "clearcoat_normal_scale", n.scale);
    return d;
}

void addVertexColours(const AccessorData& colours, const std::string& file, const std::string& ptr,
                      const FileLoc& loc, ParamSet* params) {
    const size_t n = size_t(colours.components);
    std::vector<double> rgb, alpha;
    rgb.reserve(3 * colours.count);
    if (n == 4) alpha.reserve(colours.count);
    for (size_t i = 0; i < colours.values.size(); ++i) {
        double c = colours.values[i];
        if (!(c >= 0 && c <= 1))
            fail(file,
                 "vertex colour " + std::to_string(i / n) + " has component " + std::to_string(c) +
                     " outside 0..1 (COLOR_0 is float, or a normalised unsigned byte or short)",
                 ptr);
        (i % n == 3 ? alpha : rgb).push_back(c);
    }
    params->add("colours", loc, ParamValue::ofNumbers(std::move(rgb), loc));
    if (n == 4) params->add("alphas", loc, ParamValue::ofNumbers(std::move(alpha), loc));
}

ObjectDesc defaultMaterialDesc(const std::string& file) {
    return pbrMaterial(Factors{}, file);
}

std::vector<std::string> unappliedTextureSlots(const tinygltf::Material& m) {
    std::vector<std::string> slots;
    // Occlusion would only darken Whitted's ambient term, which the pbr material leaves at 0.
    if (m.occlusionTexture.index >= 0) slots.emplace_back("occlusionTexture");
    // Textures of extensions are objects with an "index" inside the extension's object.
    for (const auto& [name, value] : m.extensions) {
        if (!value.IsObject() || texturesApplied(name)) continue;
        for (const std::string& key : value.Keys())
            if (const tinygltf::Value& v = value.Get(key); v.IsObject() && v.Has("index"))
                slots.push_back(std::string(name).append(".").append(key));
    }
    return slots;
}

CameraDesc cameraDesc(const tinygltf::Model& model, size_t index, const Matrix4& worldFromCamera,
                      size_t node, const std::string& file) {
    const tinygltf::Camera& c = model.cameras[index];
    std::string ptr = pointer("cameras", index);
    Vec3d position = origin(worldFromCamera);
    Vec3d forward = -axis(worldFromCamera, 2), up = axis(worldFromCamera, 1);
    if (!(length(forward) > 0) || !(length(up) > 0))
        fail(file, "the camera's node transform collapses its view direction",
             pointer("nodes", node));
    CameraDesc out;
    if (c.type == "perspective") {
        const tinygltf::PerspectiveCamera& p = c.perspective;
        // glTF's yfov is the vertical field of view in radians, as Glint's fov is in degrees.
        if (!(p.yfov > 0 && p.yfov < kPiD))
            fail(file, "must be in (0, pi)", ptr + "/perspective/yfov");
        out.desc = object("perspective", file);
        add(out.desc, "fov", p.yfov * 180 / kPiD);
        if (p.aspectRatio > 0) out.aspect = p.aspectRatio;
    } else if (c.type == "orthographic") {
        const tinygltf::OrthographicCamera& o = c.orthographic;
        // xmag and ymag are half the view's width and height; Glint's height is the whole.
        if (o.xmag == 0) fail(file, "must not be zero", ptr + "/orthographic/xmag");
        if (o.ymag == 0) fail(file, "must not be zero", ptr + "/orthographic/ymag");
        out.desc = object("orthographic", file);
        add(out.desc, "height", 2 * std::abs(o.ymag));
        out.aspect = std::abs(o.xmag / o.ymag);
    } else {
        fail(file, "camera type '" + c.type + "' is neither perspective nor orthographic",
             ptr + "/type");
    }
    // The look-at point is one unit ahead: only the direction matters.
    add(out.desc, "position", position);
    add(out.desc, "look_at", position + normalize(forward));
    add(out.desc, "up", up);
    return out;
}

ObjectDesc lightDesc(const tinygltf::Model& model, size_t index, const Matrix4& worldFromLight,
                     size_t node, const std::string& file) {
    const tinygltf::Light& l = model.lights[index];
    std::string ptr = "/extensions/KHR_lights_punctual/lights/" + std::to_string(index);
    Vec3d colour{1, 1, 1};
    if (!l.color.empty()) colour = colourFactor(l.color, 3, 1, file, ptr + "/color");
    double intensity =
        factor(l.intensity, 0, std::numeric_limits<double>::max(), file, ptr + "/intensity");
    Vec3d position = origin(worldFromLight), direction = -axis(worldFromLight, 2);
    if (l.type != "point" && !(length(direction) > 0))
        fail(file, "the light's node transform collapses its direction", pointer("nodes", node));
    ObjectDesc d;
    if (l.type == "point" || l.type == "spot") {
        // Candela (lm/sr) are read as Glint's W/sr: one glTF unit of intensity is one unit of
        // radiant intensity, irradiance intensity / d^2.
        d = object(l.type.c_str(), file);
        add(d, "position", position);
        addBool(d, "inverse_square", true);
        if (l.type == "spot") {
            double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
            if (!(outer > 0 && outer <= kPiD / 2))
                fail(file, "must be in (0, pi/2]", ptr + "/spot/outerConeAngle");
            if (!(inner >= 0 && inner < outer))
                fail(file, "must be from 0 to below outerConeAngle", ptr + "/spot/innerConeAngle");
            add(d, "point_at", position + normalize(direction));
            add(d, "radius", inner * 180 / kPiD);
            add(d, "falloff", outer * 180 / kPiD);
        }
    } else if (l.type == "directional") {
        // Lux are read as W/m^2. Glint's directional intensity is the radiance of a white
        // Lambertian surface facing the light, irradiance / pi.
        d = object("directional", file);
        add(d, "direction", direction);
        intensity /= kPiD;
    } else {
        fail(file, "light type '" + l.type + "' is not point, spot or directional", ptr + "/type");
    }
    add(d, "colour", colour);
    add(d, "intensity", intensity);
    return d;
}

ObjectDesc lookAtCamera(const Vec3d& eye, const Vec3d& target, double fovDegrees,
                        const std::string& file) {
    ObjectDesc d = object("perspective", file);
    add(d, "position", eye);
    add(d, "look_at", target);
    add(d, "up", Vec3d{0, 1, 0});
    add(d, "fov", fovDegrees);
    return d;
}

}  // namespace glint::gltf
