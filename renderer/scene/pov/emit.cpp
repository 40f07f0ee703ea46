// SPDX-License-Identifier: Apache-2.0
// The parsed scene, described to Glint's SceneBuilder: POV-Ray's left-handed world is mirrored
// into Glint's right-handed one once (setGlintFromWorld), so every value keeps POV-Ray's numbers.
// Unions are flattened into their operands, each with its own texture, as POV-Ray renders them;
// the other CSG operations become one Glint CSG shape.
#include "scene/pov/param_values.h"
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>

namespace glint::pov {

namespace {

ParamValue rgb(double r, double g, double b, const FileLoc& loc) {
    double a[3] = {r, g, b};
    return ParamValue::ofNumbers(std::span<const double>(a, 3), loc);
}

Vec3d normalized(const Vec3d& v) {
    double l = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x / l, v.y / l, v.z / l};
}

Vec3d crossd(const Vec3d& a, const Vec3d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

double lengthd(const Vec3d& v) {
    return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

Vec3d scaled(const Vec3d& v, double s) {
    return {v.x * s, v.y * s, v.z * s};
}

// Operands of a Glint CSG shape: nested shape objects with their placement.
ParamValue operand(const ObjectDesc& desc, const Transform& parentFromChild, const FileLoc& loc) {
    ObjectDesc d = desc;
    if (!parentFromChild.isIdentity())
        d.params.add("transform", loc, ParamValue::ofTransform(parentFromChild, loc));
    return ParamValue::ofObject(std::move(d), loc);
}

// The `screen` camera's name for a POV-Ray projection.
const char* projectionName(Camera::Type type) {
    switch (type) {
        case Camera::Type::Perspective:
            return "perspective";
        case Camera::Type::Orthographic:
            return "orthographic";
        case Camera::Type::Fisheye:
            return "fisheye";
        case Camera::Type::Omnimax:
            return "omnimax";
        case Camera::Type::UltraWideAngle:
            return "ultra_wide_angle";
        case Camera::Type::Panoramic:
            return "panoramic";
        case Camera::Type::Cylinder1:
            return "cylinder_1";
        case Camera::Type::Cylinder2:
            return "cylinder_2";
        case Camera::Type::Cylinder3:
            return "cylinder_3";
        case Camera::Type::Cylinder4:
            return "cylinder_4";
        case Camera::Type::Spherical:
            return "spherical";
    }
    return "perspective";
}

}  // namespace

bool Parser::isSolid(const Object& o) const {
    if (!o.solid) return false;
    if (o.type == "union" || o.type == "merge" || o.type == "intersection")
        for (const Object& c : o.children)
            if (!isSolid(c)) return false;
    if (o.type == "difference" && !o.children.empty()) return isSolid(o.children.front());
    return true;
}

void Parser::emitScene() {
    // Mirror z: POV-Ray's left-handed world, with its numbers kept, becomes right-handed.
    builder_.setGlintFromWorld(Transform::scale({1, 1, -1}));
    FileLoc sceneLoc{path_, 1, 1};
    ParamSet scene;
    const Colour5 bg = background_.value_or(Colour5{});
    scene.add("background", sceneLoc, rgb(bg.r, bg.g, bg.b, sceneLoc));
    scene.add("ambient_light", sceneLoc,
              rgb(ambientLight_[0], ambientLight_[1], ambientLight_[2], sceneLoc));
    builder_.setSceneParams(scene, sceneLoc);
    builder_.setRenderParams(ParamSet{}, sceneLoc);

    ObjectDesc integrator;
    integrator.type = "whitted";
    integrator.loc = integrator.typeLoc = sceneLoc;
    integrator.params.add("max_depth", sceneLoc, ParamValue::ofNumber(maxTraceLevel_, sceneLoc));
    integrator.params.add("min_weight", sceneLoc, ParamValue::ofNumber(adcBailout_, sceneLoc));
    builder_.setIntegrator(std::move(integrator));

    // POV-Ray 3.7 lights a scene of assumed_gamma g other than 1 (3.6's scenes, mostly 2.2) in
    // that gamma's space, with its colours as written, and its linear image holds the render to
    // the power g: so the output raises it (a shipped scene at 2.2 went from 13 to 79 dB so).
    // A scene before 3.7 that gives no assumed_gamma is rendered with gamma correction off:
    // its colours as written too, and its image the render decoded by POV-Ray's default
    // display gamma, the sRGB curve (incdemo/woods/ash.pov: 13.1 to 51 dB).
    bool gammaOff = !assumedGammaGiven_ && version_ < 3.7 - 1e-9;
    if (assumedGamma_ != 1 || gammaOff) {
        ObjectDesc output;
        output.type = "oiio";
        output.loc = output.typeLoc = sceneLoc;
        if (gammaOff)
            output.params.add("decode", sceneLoc, ParamValue::ofString("srgb", sceneLoc));
        else
            output.params.add("power", sceneLoc, ParamValue::ofNumber(assumedGamma_, sceneLoc));
        builder_.setOutput(std::move(output));
    }

    emitCamera();
    for (const Light& l : lights_) emitLight(l, Transform{});
    emitSkySphere();
    if (objects_.empty()) fail(sceneLoc, "the scene has no objects");
    for (const Object& o : objects_) emitObject(o, Transform{}, nullptr, nullptr, Transform{});
}

void Parser::emitCamera() {
    Camera c = camera_.value_or(Camera{});
    FileLoc loc = camera_ ? c.loc : FileLoc{path_, 1, 1};
    Vec3d d = c.direction, r = c.right, u = c.up;
    const bool planar = c.type == Camera::Type::Perspective || c.type == Camera::Type::Orthographic;
    // The angle sets direction's length from right's, for either planar projection (POV-Ray
    // 3.7); the others take it as an angle of their own.
    if (c.angle && planar)
        d = scaled(normalized(d), 0.5 * lengthd(r) / std::tan(*c.angle * 3.1415926535897932 / 360));
    if (c.lookAt) {
        // POV-Ray's look_at keeps the lengths of direction, right and up and turns them to look
        // at the point, right perpendicular to sky; right's sign keeps the frame's handedness.
        double dl = lengthd(d), ul = lengthd(u), rl = lengthd(r);
        Vec3d ud = crossd(u, d);
        double handedness = ud.x * r.x + ud.y * r.y + ud.z * r.z;
        Vec3d look{c.lookAt->x - c.location.x, c.lookAt->y - c.location.y,
                   c.lookAt->z - c.location.z};
        if (!(lengthd(look) > 0)) fail(loc, "the camera's look_at equals its location");
        d = normalized(look);
        Vec3d right = crossd(c.sky, d);
        // Looking along sky: the frame's own up decides, then its right.
        if (!(lengthd(right) > 0)) right = crossd(u, d);
        if (!(lengthd(right) > 0)) right = r;
        r = normalized(right);
        u = crossd(d, r);
        d = scaled(d, dl);
        r = scaled(r, handedness > 0 ? rl : -rl);
        u = scaled(u, ul);
    }
    // An orthographic camera given an angle, or neither up nor right, sees the area a
    // perspective one would at its look_at: right and up grow by the distance to look_at (POV-Ray's
    // default <0, 0, 1> when none is given) over direction's length.
    if (c.type == Camera::Type::Orthographic && (c.angle || (!c.upGiven && !c.rightGiven))) {
        Vec3d target = c.lookAt.value_or(Vec3d{0, 0, 1});
        double k1 = lengthd(
            Vec3d{target.x - c.location.x, target.y - c.location.y, target.z - c.location.z});
        double k2 = lengthd(d);
        if (k1 > 0 && k2 > 0) {
            r = scaled(r, k1 / k2);
            u = scaled(u, k1 / k2);
        }
    }
    Vec3d p = c.transform.point(c.location);
    d = c.transform.vector(d);
    r = c.transform.vector(r);
    u = c.transform.vector(u);
    ObjectDesc cam;
    cam.type = "screen";
    cam.loc = cam.typeLoc = loc;
    cam.params.add("position", loc, vec3(p, loc));
    cam.params.add("direction", loc, vec3(d, loc));
    cam.params.add("right", loc, vec3(r, loc));
    cam.params.add("up", loc, vec3(u, loc));
    cam.params.add("projection", loc, ParamValue::ofString(projectionName(c.type), loc));
    if (c.type == Camera::Type::Spherical) {
        double h = c.angle.value_or(360);
        cam.params.add("angle", loc, ParamValue::ofNumber(h, loc));
        cam.params.add("vertical_angle", loc,
                       ParamValue::ofNumber(c.verticalAngle.value_or(h / 2), loc));
    } else if (!planar) {
        cam.params.add("angle", loc, ParamValue::ofNumber(c.angle.value_or(90), loc));
    }
    builder_.setCamera(std::move(cam));
}

void Parser::emitSkySphere() {
    if (!sky_) return;
    const Pigment& p = *sky_;
    ObjectDesc d;
    d.type = "environment";
    d.loc = d.typeLoc = p.loc;
    if (p.pattern) {
        ObjectDesc pattern = *p.pattern;
        pattern.params.add("transform", pattern.loc,
                           ParamValue::ofTransform(p.worldFromPigment, pattern.loc));
        d.params.add("texture", p.loc, ParamValue::ofObject(std::move(pattern), p.loc));
    } else {
        const Colour5& c = p.colour;
        d.params.add("colour", p.loc, rgb(c.r, c.g, c.b, p.loc));
    }
    // POV-Ray's sky is what rays that leave see; the Whitted integrator lights with delta lights
    // only, so it lights nothing else, as in POV-Ray without radiosity.
    d.params.add("sampling", p.loc, ParamValue::ofString("uniform", p.loc));
    builder_.addLight(std::move(d));
}

void Parser::emitLight(const Light& l, const Transform& worldFromLight) {
    const FileLoc& loc = l.loc;
    ObjectDesc d;
    d.loc = d.typeLoc = loc;
    Vec3d p = worldFromLight.point(l.location), at = worldFromLight.point(l.pointAt);
    const Colour5& c = l.colour;
    switch (l.type) {
        case Light::Type::Parallel: {
            d.type = "directional";
            Vec3d dir{at.x - p.x, at.y - p.y, at.z - p.z};
            if (!(lengthd(dir) > 0)) fail(loc, "a parallel light's point_at equals its location");
            d.params.add("direction", loc, vec3(dir, loc));
            break;
        }
        case Light::Type::Spot:
        case Light::Type::Cylinder:
            d.type = "spot";
            d.params.add("position", loc, vec3(p, loc));
            d.params.add("point_at", loc, vec3(at, loc));
            {
                // POV-Ray keeps only the angles' cosines: -90 is 90, 250 is 110. A radius of 90 or
                // more has no soft edge (POV-Ray smooths only where cos radius > 0): the whole
                // hemisphere is lit. With a falloff inside the radius the radius's cone is lit, its
                // edge hard, as a falloff equal to it gives.
                auto angle = [](double a) {
                    a = std::fmod(std::fabs(a), 360.0);
                    return a > 180 ? 360 - a : a;
                };
                double radius = angle(l.radius), falloff = angle(l.falloff);
                if (radius >= 90)
                    radius = falloff = 90;
                else
                    falloff = std::max(radius, falloff);
                d.params.add("radius", loc, ParamValue::ofNumber(radius, loc));
                d.params.add("falloff", loc, ParamValue::ofNumber(falloff, loc));
            }
            d.params.add("tightness", loc, ParamValue::ofNumber(l.tightness, loc));
            break;
        case Light::Type::Point:
            d.type = "point";
            d.params.add("position", loc, vec3(p, loc));
            break;
    }
    d.params.add("colour", loc, rgb(c.r, c.g, c.b, loc));
    if (l.shadowless) d.params.add("shadowless", loc, ParamValue::ofBool(true, loc));
    if (l.area) emitAreaGrid(l, worldFromLight, &d);
    if (l.type != Light::Type::Parallel && l.fadeDistance > 0 && l.fadePower > 0) {
        d.params.add("fade_distance", loc, ParamValue::ofNumber(l.fadeDistance, loc));
        d.params.add("fade_power", loc, ParamValue::ofNumber(l.fadePower, loc));
    }
    builder_.addLight(std::move(d));
}

void Parser::emitAreaGrid(const Light& l, const Transform& worldFromLight, ObjectDesc* d) {
    const FileLoc& loc = l.loc;
    if (l.type == Light::Type::Parallel) {
        unsupported(loc, "area_light on a parallel light (rendered with hard shadows)");
        return;
    }
    if (l.jitter) warnOnce(loc, "area_light jitter is random: the grid is sampled without it");
    // Glint's light plugins take up to 1024 points a side (glint::lights::kMaxAreaGridSize).
    constexpr int kMaxSize = 1024;
    if (l.size1 > kMaxSize || l.size2 > kMaxSize)
        warnOnce(loc, "area_light grids over 1024 points a side are sampled at 1024");
    d->params.add("area_axis1", loc, vec3(worldFromLight.vector(l.axis1), loc));
    d->params.add("area_axis2", loc, vec3(worldFromLight.vector(l.axis2), loc));
    d->params.add("area_size1", loc, ParamValue::ofNumber(std::min(l.size1, kMaxSize), loc));
    d->params.add("area_size2", loc, ParamValue::ofNumber(std::min(l.size2, kMaxSize), loc));
    d->params.add("area_adaptive", loc, ParamValue::ofNumber(std::max(l.adaptive, 0), loc));
    if (l.circular) d->params.add("area_circular", loc, ParamValue::ofBool(true, loc));
    if (l.orient) d->params.add("area_orient", loc, ParamValue::ofBool(true, loc));
}

std::string Parser::classicFor(const Texture* tex, const Interior* interior,
                               const Transform& worldFromPigment, const FileLoc& loc) {
    const Texture& t = tex ? *tex : defaultTexture_;
    std::string key =
        t.pigment.pattern || t.normal ? transformKey(worldFromPigment) : std::string();
    auto k = std::make_tuple(tex, interior, key);
    if (auto it = materials_.find(k); it != materials_.end()) return it->second;
    std::string name = "pov#" + std::to_string(++materialCount_);
    ObjectDesc m;
    m.type = "classic";
    m.loc = m.typeLoc = t.pigment.loc.file.empty() ? loc : t.pigment.loc;
    const FileLoc& l = m.loc;
    const Finish& f = t.finish;
    const Colour5& c = t.pigment.colour;
    auto num = [&](const char* param, double v) {
        m.params.add(param, l, ParamValue::ofNumber(v, l));
    };
    auto col = [&](const char* param, const std::array<double, 3>& v) {
        m.params.add(param, l, rgb(v[0], v[1], v[2], l));
    };
    if (t.pigment.pattern) {
        ObjectDesc pattern = *t.pigment.pattern;
        const Transform& placement =
            t.pigment.uvMapping ? t.pigment.uvFromPigment : worldFromPigment;
        pattern.params.add("transform", pattern.loc,
                           ParamValue::ofTransform(placement, pattern.loc));
        if (t.pigment.uvMapping)
            pattern.params.add("uv_mapping", pattern.loc, ParamValue::ofBool(true, pattern.loc));
        m.params.add("pigment", l, ParamValue::ofObject(std::move(pattern), l));
    } else {
        m.params.add("pigment", l, rgb(c.r, c.g, c.b, l));
        // POV-Ray lets filter and transmit go past 1 (bwstripe.pov's transmit 100 before the
        // camera turns every shade into black or white); Glint's surfaces pass at most all.
        if (!(c.filter >= 0 && c.filter <= 1 && c.transmit >= 0 && c.transmit <= 1))
            warnOnce(l, "filter or transmit outside 0 to 1 (clamped to that range)");
        num("filter", std::clamp(c.filter, 0.0, 1.0));
        num("transmit", std::clamp(c.transmit, 0.0, 1.0));
    }
    if (t.normal) {
        // worldFromPigment is the pigment's placement after what the texture was applied to;
        // the normal sits under the same transformations, after its own.
        Transform worldFromNormal =
            worldFromPigment * t.pigment.worldFromPigment.inverse() * t.normal->worldFromNormal;
        ObjectDesc pattern = *t.normal->pattern;
        const FileLoc& nl = pattern.loc;
        pattern.params.add("bump_size", nl, ParamValue::ofNumber(t.normal->bumpSize, nl));
        pattern.params.add("accuracy", nl, ParamValue::ofNumber(t.normal->accuracy, nl));
        pattern.params.add("transform", nl, ParamValue::ofTransform(worldFromNormal, nl));
        m.params.add("normal", l, ParamValue::ofObject(std::move(pattern), l));
    }
    col("ambient", f.ambient);
    col("emission", f.emission);
    num("diffuse", f.diffuse);
    num("brilliance", f.brilliance);
    num("phong", f.phong);
    num("phong_size", f.phongSize);
    num("specular", f.specular);
    num("roughness", f.roughness);
    num("metallic", f.metallic);
    col("reflection_min", f.reflectionMin);
    col("reflection_max", f.reflectionMax);
    if (f.reflectionFresnel) m.params.add("reflection_fresnel", l, ParamValue::ofBool(true, l));
    num("reflection_falloff", f.reflectionFalloff);
    num("reflection_exponent", f.reflectionExponent);
    num("reflection_metallic", f.reflectionMetallic);
    if (f.conserveEnergy) m.params.add("conserve_energy", l, ParamValue::ofBool(true, l));
    if (interior) {
        num("ior", interior->ior);
        num("fade_distance", interior->fadeDistance);
        num("fade_power", interior->fadePower);
        col("fade_colour", interior->fadeColour);
    }
    builder_.addMaterial(name, l, std::move(m));
    materials_[k] = name;
    return name;
}

ObjectDesc Parser::shapeDesc(const Object& o, const FileLoc& loc, bool isOperand,
                             Transform* inner) {
    ObjectDesc d;
    d.type = o.type;
    d.loc = d.typeLoc = o.loc;
    if (o.type == "quadric") {
        // POV-Ray's quadric is unbounded; Glint's is clipped by a box: a large one. As a CSG
        // operand it must be a solid, and the box's faces then close it far away.
        d.params = o.params;
        d.params.add("bounds_min", loc, vec3({-1e6, -1e6, -1e6}, loc));
        d.params.add("bounds_max", loc, vec3({1e6, 1e6, 1e6}, loc));
        if (isOperand) d.params.add("closed", loc, ParamValue::ofBool(true, loc));
        return d;
    }
    if (o.children.empty()) {
        d.params = o.params;
        if (o.type == "implicit" && isOperand && o.solid) {
            // A poly left open by its bound is a solid all the same: as a CSG operand the
            // container closes it.
            ParamSet closed;
            for (const Param& q : o.params.items())
                if (q.name != "open") closed.add(q.name, q.nameLoc, q.value);
            d.params = std::move(closed);
        }
        return d;
    }
    // POV-Ray's difference is the intersection of the first operand with the others inverted;
    // Glint's is the first minus the union of the others. Inverted operands of an intersection
    // move to the subtracted side, the rest stay intersected.
    std::vector<ParamValue> positive, negative;
    for (size_t i = 0; i < o.children.size(); ++i) {
        const Object& c = o.children[i];
        bool inverted = c.inverse != (o.type == "difference" && i > 0);
        if (!isSolid(c)) {
            // POV-Ray clips such a surface by the other operands; Glint's CSG classifies
            // crossings of solids only.
            warnOnce(c.loc, "an operand of " + o.type +
                                " that is not a solid (open, a disc, a mesh or a polygon) is "
                                "left out of it");
            continue;
        }
        Transform childInner;
        ObjectDesc cd = shapeDesc(c, loc, true, &childInner);
        ParamValue v = operand(cd, c.worldFromObject * childInner, c.loc);
        if (inverted && (o.type == "difference" || o.type == "intersection"))
            negative.push_back(std::move(v));
        else
            positive.push_back(std::move(v));
    }
    std::string type = o.type == "difference" ? "intersection" : o.type;
    // Glint's union keeps its operands' inner surfaces and so is no solid that CSG can cut
    // with; as an operand it is the merge of them, the same solid. (POV-Ray would also show the
    // inner surfaces where a cut lays them open.)
    if (isOperand && type == "union") type = "merge";
    if (positive.empty()) fail(o.loc, "every operand of this " + o.type + " is inverted");
    if (negative.empty()) {
        if (positive.size() == 1) {
            // One operand left: it stands for the whole, its placement handed out separately.
            ObjectDesc only = *positive.front().object;
            if (const Param* t = only.params.find("transform")) {
                *inner = t->value.transform;
                ParamSet rest;
                for (const Param& q : only.params.items())
                    if (q.name != "transform") rest.add(q.name, q.nameLoc, q.value);
                only.params = std::move(rest);
            }
            return only;
        }
        d.type = type;
        d.params.add("children", loc, ParamValue::ofList(std::move(positive), loc));
        return d;
    }
    ParamValue first;
    if (positive.size() == 1) {
        first = std::move(positive.front());
    } else {
        ObjectDesc inter;
        inter.type = "intersection";
        inter.loc = inter.typeLoc = o.loc;
        inter.params.add("children", loc, ParamValue::ofList(std::move(positive), loc));
        first = ParamValue::ofObject(std::move(inter), loc);
    }
    std::vector<ParamValue> children;
    children.push_back(std::move(first));
    for (ParamValue& n : negative) children.push_back(std::move(n));
    d.type = "difference";
    d.params.add("children", loc, ParamValue::ofList(std::move(children), loc));
    return d;
}

void Parser::emitObject(const Object& o, const Transform& worldFromParent,
                        const std::shared_ptr<const Texture>& inherited,
                        const std::shared_ptr<const Interior>& inheritedInterior,
                        const Transform& worldFromInheritedPigment) {
    Transform worldFromObject = worldFromParent * o.worldFromObject;
    std::shared_ptr<const Texture> tex = o.texture ? o.texture : inherited;
    Transform worldFromPigment = o.texture ? worldFromParent * o.texture->pigment.worldFromPigment
                                           : worldFromInheritedPigment;
    std::shared_ptr<const Interior> interior = o.interior ? o.interior : inheritedInterior;
    if (o.type == "union") {
        for (const Object& c : o.children)
            emitObject(c, worldFromObject, tex, interior, worldFromPigment);
        return;
    }
    if (!o.children.empty()) {
        // One material for the whole CSG shape: its own or inherited texture, else the first
        // operand's that has one. An operand's own texture, which POV-Ray shows on the part of
        // the surface that operand makes (a difference's cut faces), is then lost: say so,
        // whether the texture that wins came from the operands or from outside.
        bool fromOutside = tex != nullptr;
        if (!tex)
            for (const Object& c : o.children)
                if (c.texture) {
                    tex = c.texture;
                    worldFromPigment = worldFromObject * c.texture->pigment.worldFromPigment;
                    if (!interior) interior = c.interior;
                    break;
                }
        for (const Object& c : o.children)
            if (c.texture && c.texture != tex) {
                warnOnce(c.loc, "operands of " + o.type + " with their own textures take " +
                                    (fromOutside ? "the " + o.type + "'s" : "the first one's") +
                                    " for now");
                break;
            }
    }
    if (tex && tex->pigment.uvMapping && tex->pigment.pattern) {
        // Shapes whose uv is POV-Ray's: the sphere's longitude and latitude, a mesh's own.
        bool povUv = o.type == "sphere" || (o.type == "mesh" && o.params.find("uvs"));
        if (!povUv)
            unsupported(o.loc, "uv_mapping on a " + o.type + " (its uv is not POV-Ray's there)");
    }
    std::string material = materialFor(tex.get(), interior.get(), worldFromPigment, o.loc);
    Transform inner;
    ObjectDesc desc = shapeDesc(o, o.loc, false, &inner);
    if (desc.type.empty()) return;
    size_t asset = builder_.addShape(std::move(desc));
    builder_.placeShape(asset, worldFromObject * inner, material, o.loc, "", o.loc);
    if (o.noShadow) builder_.castNoShadows(asset);
}

}  // namespace glint::pov
