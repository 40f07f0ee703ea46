// SPDX-License-Identifier: Apache-2.0
// The top level of a scene file, and the items that are not objects: camera, light_source,
// global_settings, background.
#include "scene/pov/parser.h"

#include <cmath>

namespace glint::pov {

void Parser::run() {
    pushFile(path_, FileLoc{path_, 0, 0});
    parseTopLevel();
    if (!controls_.empty())
        fail(controls_.back().loc, "this block has no #end before the end of the file");
    emitScene();
}

void Parser::parseTopLevel() {
    for (;;) {
        const Token& k = peek();
        if (k.kind == Token::Kind::End) break;
        if (k.is("camera")) {
            Token c = next();
            if (camera_) warnOnce(c.loc, "a second camera replaces the first, as in POV-Ray");
            camera_ = parseCamera(nullptr);
            camera_->loc = c.loc;
        } else if (k.is("light_source")) {
            Token l = next();
            lights_.push_back(parseLight(nullptr));
            lights_.back().loc = l.loc;
            takeLooksLike(lights_.back());
        } else if (isObjectKeyword(k)) {
            Object o = parseObject();
            for (Light& l : o.lights) {
                l.transform(o.worldFromObject);
                lights_.push_back(l);
                takeLooksLike(lights_.back());
            }
            o.lights.clear();
            if (!o.type.empty()) objects_.push_back(std::move(o));
        } else if (k.is("global_settings")) {
            next();
            parseGlobalSettings();
        } else if (k.is("background")) {
            next();
            parseBackground();
        } else if (k.is("sky_sphere")) {
            next();
            // A later sky_sphere replaces an earlier one, as in POV-Ray.
            if (std::optional<Pigment> sky = parseSkySphere()) sky_ = std::move(sky);
        } else if (k.is("fog") || k.is("media") || k.is("atmosphere") || k.is("rainbow") ||
                   k.is("photons") || k.is("radiosity")) {
            Token w = next();
            unsupported(w.loc, "'" + w.text + "'");
            skipBlock();
        } else if (k.is(";")) {
            next();
        } else if (k.is("default") || k.is("declare")) {
            // POV-Ray still reads these old directives without their '#'.
            Token d = next();
            d.kind = Token::Kind::Directive;
            directive(d);
        } else {
            expected("an object, camera, light_source, global_settings or a directive");
        }
    }
}

Camera Parser::parseCamera(const Camera* base) {
    Camera c = base ? *base : Camera{};
    expect("{");
    if (peek().kind == Token::Kind::Identifier) {
        const Value* v = lookup(peek().text);
        if (v && v->type == Value::Type::Camera) {
            next();
            c = *v->camera;
        }
    }
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        Transform t;
        if (parseTransformation(&t)) {
            c.transform = t * c.transform;
            continue;
        }
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("perspective")) {
            c.type = Camera::Type::Perspective;
        } else if (w.is("orthographic")) {
            c.type = Camera::Type::Orthographic;
        } else if (w.is("fisheye")) {
            c.type = Camera::Type::Fisheye;
        } else if (w.is("omnimax")) {
            c.type = Camera::Type::Omnimax;
        } else if (w.is("ultra_wide_angle")) {
            c.type = Camera::Type::UltraWideAngle;
        } else if (w.is("panoramic")) {
            c.type = Camera::Type::Panoramic;
        } else if (w.is("spherical")) {
            c.type = Camera::Type::Spherical;
        } else if (w.is("cylinder")) {
            const Token& at = peek();
            double kind = parseFloat();
            constexpr Camera::Type kCylinders[] = {Camera::Type::Cylinder1, Camera::Type::Cylinder2,
                                                   Camera::Type::Cylinder3,
                                                   Camera::Type::Cylinder4};
            if (!(kind >= 1 && kind < 5))
                fail(at.loc,
                     "a cylinder camera is of type 1, 2, 3 or 4, not " + std::to_string(kind));
            c.type = kCylinders[int(kind) - 1];
        } else if (w.is("mesh_camera") || w.is("user_defined")) {
            fail(w.loc, "the " + w.text +
                            " camera is not supported (perspective, orthographic, fisheye, "
                            "omnimax, ultra_wide_angle, panoramic, cylinder 1-4, spherical)");
        } else if (w.is("location")) {
            c.location = parseVector3();
        } else if (w.is("direction")) {
            c.direction = parseVector3();
        } else if (w.is("up")) {
            c.up = parseVector3();
            c.upGiven = true;
        } else if (w.is("right")) {
            c.right = parseVector3();
            c.rightGiven = true;
        } else if (w.is("sky")) {
            c.sky = parseVector3();
        } else if (w.is("look_at")) {
            c.lookAt = parseVector3();
        } else if (w.is("angle")) {
            c.angle = parseFloat();
            if (c.type == Camera::Type::Spherical) {
                // Horizontal, then (comma optional) vertical, as POV-Ray reads them.
                accept(",");
                if (startsFloat()) c.verticalAngle = parseFloat();
                if (!(*c.angle > 0) || (c.verticalAngle && !(*c.verticalAngle > 0)))
                    fail(w.loc, "a spherical camera's angles must be positive");
            } else if (c.type == Camera::Type::Perspective ||
                       c.type == Camera::Type::Orthographic) {
                if (accept(",")) parseFloat();
                if (!(*c.angle > 0 && *c.angle < 180))
                    fail(w.loc, "a camera's angle must be between 0 and 180 degrees");
            } else if (!(*c.angle > 0)) {
                fail(w.loc, "a camera's angle must be positive");
            }
        } else if (w.is("aperture") || w.is("blur_samples") || w.is("focal_point") ||
                   w.is("confidence") || w.is("variance")) {
            if (w.is("focal_point"))
                parseVector3();
            else
                parseFloat();
            if (w.is("blur_samples") && accept(",")) parseFloat();
            unsupported(w.loc, "focal blur ('" + w.text + "')");
        } else if (w.is("normal")) {
            unsupported(w.loc, "camera normal perturbation");
            skipBlock();
        } else {
            fail(w.loc,
                 "expected a camera item (location, look_at, right, up, angle, ...) or "
                 "'}', found " +
                     describe(w));
        }
    }
    expect("}");
    return c;
}

Light Parser::parseLight(const Light* base) {
    Light l = base ? *base : Light{};
    expect("{");
    bool fromIdentifier = false;
    if (peek().kind == Token::Kind::Identifier) {
        const Value* v = lookup(peek().text);
        if (v && v->type == Value::Type::Light) {
            next();
            l = *v->light;
            fromIdentifier = true;
        }
    }
    if (!fromIdentifier) {
        l.location = parseVector3();
        accept(",");
        l.colour = parseColour();
    }
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        Transform t;
        if (parseTransformation(&t)) {
            l.transform(t);
            continue;
        }
        if (k.kind == Token::Kind::End) expected("'}'");
        if (k.is("color") || k.is("colour") || k.is("rgb")) {
            l.colour = parseColour();
            continue;
        }
        Token w = next();
        if (w.is("spotlight")) {
            l.type = Light::Type::Spot;
        } else if (w.is("parallel")) {
            l.type = Light::Type::Parallel;
        } else if (w.is("cylinder")) {
            unsupported(w.loc, "cylindrical lights (rendered as spotlights)");
            l.type = Light::Type::Spot;
        } else if (w.is("point_at")) {
            l.pointAt = parseVector3();
        } else if (w.is("radius")) {
            l.radius = parseFloat();
        } else if (w.is("falloff")) {
            l.falloff = parseFloat();
        } else if (w.is("tightness")) {
            l.tightness = parseFloat();
        } else if (w.is("fade_distance")) {
            l.fadeDistance = parseFloat();
        } else if (w.is("fade_power")) {
            l.fadePower = parseFloat();
        } else if (w.is("shadowless")) {
            l.shadowless = true;
        } else if (w.is("area_light")) {
            l.area = true;
            l.axis1 = parseVector3();
            expect(",");
            l.axis2 = parseVector3();
            expect(",");
            l.size1 = std::max(1, truncateTo<int>(parseFloat()));
            expect(",");
            l.size2 = std::max(1, truncateTo<int>(parseFloat()));
        } else if (w.is("adaptive")) {
            l.adaptive = truncateTo<int>(parseFloat());
        } else if (w.is("jitter")) {
            l.jitter = true;
        } else if (w.is("circular")) {
            l.circular = true;
        } else if (w.is("orient")) {
            l.orient = true;
        } else if (w.is("area_illumination")) {
            bool on = true;
            if (peek().kind == Token::Kind::Number || peek().is("on") || peek().is("off") ||
                peek().is("true") || peek().is("false"))
                on = parseFloat() != 0;
            if (on) unsupported(w.loc, "area_illumination (shaded from the light's centre)");
        } else if (w.is("media_interaction") || w.is("media_attenuation")) {
            if (peek().kind == Token::Kind::Number || peek().is("on") || peek().is("off") ||
                peek().is("true") || peek().is("false"))
                parseFloat();
        } else if (w.is("looks_like")) {
            if (l.looksLike) fail(w.loc, "only one looks_like per light_source");
            l.looksLike = std::make_shared<Object>(parseLooksLike(l.location));
        } else if (w.is("projected_through") || w.is("photons")) {
            unsupported(w.loc, "'" + w.text + "'");
            skipBlock();
        } else {
            fail(w.loc,
                 "expected a light_source item (spotlight, point_at, area_light, "
                 "fade_distance, ...) or '}', found " +
                     describe(w));
        }
    }
    expect("}");
    return l;
}

Object Parser::parseLooksLike(const Vec3d& at) {
    Nest nest(*this);
    expect("{");
    Object o;
    // An object, or the name of a declared one (POV-Ray reads both).
    const Value* declared = peek().kind == Token::Kind::Identifier ? lookup(peek().text) : nullptr;
    if (declared && declared->type == Value::Type::Object) {
        Token name = next();
        countObjects(declared->object->nodes, name.loc);
        o = *declared->object;
        o.loc = name.loc;
    } else {
        if (!isObjectKeyword(peek())) expected("an object or an object identifier");
        o = parseObject();
    }
    // POV-Ray moves the object to where the light is when looks_like is read; what follows in
    // the light moves both.
    o.transform(Transform::translate(at));
    while (!peek().is("}")) {
        if (peek().kind == Token::Kind::End) expected("'}'");
        if (!parseObjectModifier(o)) expected("an object modifier or '}'");
    }
    expect("}");
    o.noShadow = true;
    return o;
}

void Parser::takeLooksLike(Light& l) {
    if (!l.looksLike) return;
    Object o = *l.looksLike;
    l.looksLike.reset();
    if (!o.type.empty()) objects_.push_back(std::move(o));
}

void Parser::parseGlobalSettings() {
    expect("{");
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("assumed_gamma")) {
            if (peek().is("srgb")) {
                next();
                unsupported(w.loc, "assumed_gamma srgb (taken as 2.2)");
                assumedGamma_ = 2.2;
            } else {
                assumedGamma_ = parseFloat();
            }
            assumedGammaGiven_ = true;
            if (!(assumedGamma_ > 0)) fail(w.loc, "assumed_gamma must be positive");
        } else if (w.is("max_trace_level")) {
            double v = parseFloat();
            if (!(v >= 1)) fail(w.loc, "max_trace_level must be at least 1");
            maxTraceLevel_ = int(std::min(v, 64.0));
            if (v > 64) warnOnce(w.loc, "max_trace_level is capped at 64");
        } else if (w.is("adc_bailout")) {
            adcBailout_ = parseFloat();
        } else if (w.is("ambient_light")) {
            Colour5 c = parseColour();
            ambientLight_ = {c.r, c.g, c.b};
        } else if (w.is("number_of_waves") || w.is("max_intersections") ||
                   w.is("irid_wavelength") || w.is("noise_generator") || w.is("mm_per_unit") ||
                   w.is("hf_gray_16") || w.is("charset")) {
            if (w.is("irid_wavelength"))
                parseColour();
            else if (w.is("charset"))
                next();
            else if (!w.is("hf_gray_16") || peek().kind == Token::Kind::Number)
                parseFloat();
            if (w.is("noise_generator")) unsupported(w.loc, "global noise_generator");
        } else if (w.is("radiosity") || w.is("photons") || w.is("subsurface")) {
            unsupported(w.loc, "'" + w.text + "'");
            skipBlock();
        } else {
            fail(w.loc,
                 "expected a global setting (assumed_gamma, max_trace_level, "
                 "adc_bailout, ambient_light, ...) or '}', found " +
                     describe(w));
        }
    }
    expect("}");
}

void Parser::parseBackground() {
    expect("{");
    background_ = parseColour();
    expect("}");
}

std::optional<Pigment> Parser::parseSkySphere() {
    Nest nest(*this);
    expect("{");
    std::optional<Pigment> pigment;
    Transform worldFromSky;
    if (peek().kind == Token::Kind::Identifier) {
        const Value* v = lookup(peek().text);
        if (v && v->type == Value::Type::SkySphere) {
            next();
            if (v->pigment) pigment = *v->pigment;
        }
    }
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        Transform t;
        if (parseTransformation(&t)) {
            worldFromSky = t * worldFromSky;
            continue;
        }
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("pigment")) {
            Pigment layer = parsePigment(nullptr);
            // POV-Ray lays later pigments over earlier ones through their transparency.
            if (pigment)
                unsupported(w.loc, "sky_sphere pigments after the first (layered skies)");
            else
                pigment = std::move(layer);
        } else if (w.is("emission")) {
            unsupported(w.loc, "sky_sphere emission (the pigment is the sky's colour)");
            parseColour();
        } else {
            fail(w.loc, "expected a sky_sphere item (pigment, a transformation) or '}', found " +
                            describe(w));
        }
    }
    expect("}");
    if (pigment) pigment->worldFromPigment = worldFromSky * pigment->worldFromPigment;
    return pigment;
}

}  // namespace glint::pov
