// SPDX-License-Identifier: Apache-2.0
// Geometric objects, CSG and transformations. Each object keeps its parameters in its own object
// space, as Glint's shape plugins take them, and its placement as a Transform in POV-Ray's world
// (left-handed; emit.cpp mirrors once for all).
#include "scene/pov/param_values.h"
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace glint::pov {

namespace {

// Objects POV-Ray has that Glint does not render (yet): a warning, and the object is skipped.
const std::set<std::string> kUnsupportedObjects = {
    "lathe",      "sor",          "prism", "height_field", "text",   "julia_fractal",
    "parametric", "sphere_sweep", "ovus",  "lemon",        "fractal"};

const std::set<std::string> kObjectKeywords = {
    "sphere",       "box",           "cylinder",      "cone",       "plane",           "disc",
    "torus",        "quadric",       "polygon",       "triangle",   "smooth_triangle", "mesh",
    "mesh2",        "union",         "intersection",  "difference", "merge",           "object",
    "light_source", "isosurface",    "blob",          "poly",       "cubic",           "quartic",
    "polynomial",   "bicubic_patch", "superellipsoid"};

}  // namespace

void Light::transform(const Transform& t) {
    location = t.point(location);
    pointAt = t.point(pointAt);
    axis1 = t.vector(axis1);
    axis2 = t.vector(axis2);
    if (looksLike) {
        auto moved = std::make_shared<Object>(*looksLike);
        moved->transform(t);
        looksLike = std::move(moved);
    }
}

void Object::transform(const Transform& t) {
    worldFromObject = t * worldFromObject;
    if (texture) {
        auto tex = std::make_shared<Texture>(*texture);
        tex->transform(t);
        texture = std::move(tex);
    }
}

bool Parser::isObjectKeyword(const Token& t) const {
    if (t.kind != Token::Kind::Identifier) return false;
    return kObjectKeywords.count(t.text) || kUnsupportedObjects.count(t.text);
}

// ---- transformations ---------------------------------------------------------------------------

bool Parser::parseTransformation(Transform* t) {
    const Token& k = peek();
    if (k.is("translate")) {
        next();
        *t = Transform::translate(parseVector3()) * *t;
    } else if (k.is("rotate")) {
        next();
        Vec3d r = parseVector3();
        // POV-Ray rotates about x, then y, then z, with the usual matrices in its coordinates.
        *t = Transform::rotate(r.z, {0, 0, 1}) * Transform::rotate(r.y, {0, 1, 0}) *
             Transform::rotate(r.x, {1, 0, 0}) * *t;
    } else if (k.is("scale")) {
        Token s = next();
        Vec3d v = parseVector3();
        for (double* c : {&v.x, &v.y, &v.z})
            if (*c == 0) {
                // POV-Ray's own answer to a zero scale: a warning, and 1 in its place.
                warnOnce(s.loc, "a zero scale component is taken as 1, as POV-Ray does");
                *c = 1;
            }
        *t = Transform::scale(v) * *t;
    } else if (k.is("matrix")) {
        next();
        // Twelve numbers in POV-Ray's row-vector order: p' = p * M, the last row translating.
        expect("<");
        double v[12];
        for (int i = 0; i < 12; ++i) {
            if (i) expect(",");
            FileLoc loc = peek().loc;
            Value c = parseConditional(true);
            if (c.type != Value::Type::Float) fail(loc, "matrix needs 12 floats");
            v[i] = c.f;
        }
        expect(">");
        Matrix4 m;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) m.m[r][c] = v[c * 3 + r];
            m.m[r][3] = v[9 + r];
        }
        try {
            *t = Transform(m) * *t;
        } catch (const std::domain_error&) {
            fail(k.loc, "this matrix is singular");
        }
    } else if (k.is("transform")) {
        next();
        *t = parseTransformBlock() * *t;
    } else {
        return false;
    }
    return true;
}

Transform Parser::parseTransformBlock() {
    if (!peek().is("{")) {
        Token id = expectIdentifier("'{' or a transform identifier");
        const Value* v = lookup(id.text);
        if (!v || v->type != Value::Type::Transform)
            fail(id.loc, "'" + id.text + "' is not a transform");
        return *v->transform;
    }
    next();
    Transform t;
    bool invert = false;
    for (;;) {
        if (peek().is("}")) break;
        if (accept("inverse")) {
            invert = true;
            continue;
        }
        if (peek().kind == Token::Kind::Identifier && !peek().is("translate") &&
            !peek().is("rotate") && !peek().is("scale") && !peek().is("matrix") &&
            !peek().is("transform")) {
            Token id = next();
            const Value* v = lookup(id.text);
            if (!v || v->type != Value::Type::Transform)
                fail(id.loc, "expected a transformation, found '" + id.text + "'");
            t = *v->transform * t;
            continue;
        }
        if (!parseTransformation(&t)) expected("translate, rotate, scale, matrix or '}'");
    }
    expect("}");
    return invert ? t.inverse() : t;
}

// ---- objects -----------------------------------------------------------------------------------

Object Parser::openObject(const Token& t, const char* type, bool solid) {
    Object o;
    o.type = type;
    o.loc = t.loc;
    o.solid = solid;
    expect("{");
    return o;
}

Object Parser::parseObject() {
    Nest nest(*this);
    Token t = next();
    countObjects(1, t.loc);
    const std::string& k = t.text;
    Object o;
    o.loc = t.loc;
    if (kUnsupportedObjects.count(k)) {
        unsupported(t.loc, "'" + k + "' objects");
        skipBlock();
        return o;
    }
    if (k == "union" || k == "intersection" || k == "difference" || k == "merge")
        return parseCsg(t, k.c_str());
    if (k == "mesh") return parseMesh(t);
    if (k == "mesh2") return parseMesh2(t);
    if (k == "polygon") return parsePolygon(t);
    if (k == "isosurface") return parseIsosurface(t);
    if (k == "blob") return parseBlob(t);
    if (k == "poly" || k == "cubic" || k == "quartic" || k == "polynomial") return parsePoly(t);
    if (k == "bicubic_patch") return parseBicubicPatch(t);
    if (k == "superellipsoid") return parseSuperellipsoid(t);
    if (k == "triangle" || k == "smooth_triangle") return parseTriangle(t, k == "smooth_triangle");
    if (k == "light_source") {
        o.lights.push_back(parseLight(nullptr));
        o.lights.back().loc = t.loc;
        return o;
    }
    expect("{");
    if (k == "object") {
        const Token& id = peek();
        if (isObjectKeyword(id)) {
            o = parseObject();
        } else {
            Token name = expectIdentifier("an object identifier");
            const Value* v = lookup(name.text);
            if (!v) fail(name.loc, "undeclared identifier '" + name.text + "'");
            std::optional<Value> element;
            if (v->type == Value::Type::Array && peekRaw().is("[")) {
                std::shared_ptr<Array> array = v->array;
                element = array->at(parseIndices(*array, name));
                if (!element)
                    fail(name.loc, "this element of '" + name.text + "' was never assigned");
                v = &*element;
            }
            if (v->type == Value::Type::Light) {
                o.lights.push_back(*v->light);
            } else if (v->type == Value::Type::Object) {
                // Copying is as costly as making it again.
                countObjects(v->object->nodes, name.loc);
                o = *v->object;
            } else {
                fail(name.loc, "'" + name.text + "' is a " + typeName(v->type) + ", not an object");
            }
        }
        o.loc = t.loc;
        parseObjectModifiers(o);
        return o;
    }
    FileLoc loc = peek().loc;
    // The object's leading arguments in order, commas optional, as its Glint shape's
    // parameters: 'v' a vector, 'f' a float.
    auto arguments = [&](std::initializer_list<std::pair<const char*, char>> args) {
        bool first = true;
        for (auto [name, kind] : args) {
            if (!first) accept(",");
            first = false;
            FileLoc l = peek().loc;
            if (kind == 'v')
                o.params.add(name, l, vec3(parseVector3(), l));
            else
                o.params.add(name, l, number(parseFloat(), l));
        }
    };
    if (k == "sphere") {
        o.type = "sphere";
        arguments({{"center", 'v'}, {"radius", 'f'}});
    } else if (k == "box") {
        o.type = "box";
        Vec3d a = parseVector3();
        accept(",");
        Vec3d b = parseVector3();
        Vec3d lo{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
        Vec3d hi{std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
        if (lo.x == hi.x || lo.y == hi.y || lo.z == hi.z) {
            // POV-Ray draws a flat box as its two coinciding faces; Glint's box needs volume.
            warnOnce(t.loc, "a box without volume is skipped");
            parseObjectModifiers(o);
            o.type.clear();
            return o;
        }
        o.params.add("min", loc, vec3(lo, loc));
        o.params.add("max", loc, vec3(hi, loc));
    } else if (k == "cylinder") {
        o.type = "cylinder";
        arguments({{"base", 'v'}, {"cap", 'v'}, {"radius", 'f'}});
    } else if (k == "cone") {
        o.type = "cone";
        arguments({{"base", 'v'}, {"base_radius", 'f'}, {"cap", 'v'}, {"cap_radius", 'f'}});
    } else if (k == "plane") {
        o.type = "plane";
        Vec3d n = parseVector3();
        accept(",");
        double d = parseFloat();
        double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        if (!(len > 0)) fail(loc, "a plane's normal must not be zero");
        // POV-Ray normalises the normal and keeps the distance as given.
        o.params.add("normal", loc, vec3(n, loc));
        o.params.add("offset", loc, number(d, loc));
    } else if (k == "disc") {
        o.type = "disk";
        Vec3d c = parseVector3();
        accept(",");
        Vec3d n = parseVector3();
        accept(",");
        double r = parseFloat();
        double hole = 0;
        if (accept(",")) hole = parseFloat();
        o.params.add("center", loc, vec3(c, loc));
        o.params.add("normal", loc, vec3(n, loc));
        o.params.add("radius", loc, number(r, loc));
        if (hole > 0) o.params.add("inner_radius", loc, number(hole, loc));
        o.solid = false;
    } else if (k == "torus") {
        o.type = "torus";
        arguments({{"major_radius", 'f'}, {"minor_radius", 'f'}});
    } else if (k == "quadric") {
        o.type = "quadric";
        Vec3d a = parseVector3();
        accept(",");
        Vec3d b = parseVector3();
        accept(",");
        Vec3d c = parseVector3();
        accept(",");
        double j = parseFloat();
        std::vector<double> coeffs = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, j};
        o.params.add("coefficients", loc, ParamValue::ofNumbers(std::move(coeffs), loc));
    }
    parseObjectModifiers(o);
    return o;
}

void Parser::parseObjectModifiers(Object& o) {
    while (parseObjectModifier(o)) {
    }
    expect("}");
}

bool Parser::parseObjectModifier(Object& o) {
    const Token& k = peek();
    if (k.is("}")) return false;
    Transform t;
    if (parseTransformation(&t)) {
        o.transform(t);
        return true;
    }
    if (k.kind == Token::Kind::End) expected("'}'");
    if (k.is("pigment") || k.is("finish") || k.is("normal")) {
        Texture tex = o.texture ? *o.texture : defaultTexture_;
        Token start = k;
        parseTextureItems(tex, start);
        o.texture = std::make_shared<Texture>(std::move(tex));
        return true;
    }
    Token w = next();
    if (w.is("texture")) {
        expect("{");
        Texture tex = defaultTexture_;
        parseTextureItems(tex, w);
        // A texture on an object that has one (its own, or a declared object's) lies on top.
        if (o.texture) tex = layerOver(std::move(tex), *o.texture, w.loc);
        o.texture = std::make_shared<Texture>(std::move(tex));
    } else if (w.is("interior")) {
        o.interior = std::make_shared<Interior>(parseInterior(o.interior.get()));
    } else if (w.is("material")) {
        parseMaterial(o);
    } else if (w.is("no_shadow")) {
        o.noShadow = true;
    } else if (w.is("hollow")) {
        o.hollow = true;
        if (startsFloat()) o.hollow = parseFloat() != 0;
    } else if (w.is("inverse")) {
        o.inverse = !o.inverse;
    } else if (w.is("open")) {
        if (o.type != "cylinder" && o.type != "cone")
            fail(w.loc, "'open' applies to cylinders and cones");
        o.params.add("open", w.loc, ParamValue::ofBool(true, w.loc));
        o.solid = false;
    } else if (w.is("sturm") || w.is("smooth") || w.is("double_illuminate") || w.is("no_image") ||
               w.is("no_reflection") || w.is("no_radiosity") || w.is("uv_mapping")) {
        if (!w.is("sturm") && !w.is("smooth")) unsupported(w.loc, "'" + w.text + "'");
    } else if (w.is("clipped_by")) {
        expect("{");
        Object clip;
        clip.type = "intersection";
        clip.loc = w.loc;
        adopt(clip, std::move(o), w.loc);
        while (!peek().is("}")) {
            if (!isObjectKeyword(peek())) expected("an object in clipped_by");
            Object c = parseObject();
            FileLoc at = c.loc;
            if (!c.type.empty()) adopt(clip, std::move(c), at);
        }
        expect("}");
        if (clip.children.size() == 1) {
            o = std::move(clip.children.front());
            return true;
        }
        if (clip.children.front().unbounded && clip.children.size() == 2 &&
            polyContainer(clip.children.front(), clip.children.back(), true)) {
            o = std::move(clip.children.front());
            return true;
        }
        warnOnce(w.loc, "clipped_by is rendered as an intersection (the cut is capped)");
        o = std::move(clip);
        o.texture = o.children.front().texture;
        o.interior = o.children.front().interior;
    } else if (w.is("bounded_by")) {
        // A bounding hint: Glint bounds every object itself.
        expect("{");
        std::vector<Object> bounds;
        while (!peek().is("}")) {
            if (accept("clipped_by")) continue;
            bounds.push_back(parseObject());
        }
        expect("}");
        // A poly is unbounded: POV-Ray's bound is where Glint looks for it.
        if (o.unbounded && bounds.size() == 1) polyContainer(o, bounds.front(), false);
    } else if (w.is("photons") || w.is("radiosity") || w.is("interior_texture")) {
        unsupported(w.loc, "'" + w.text + "'");
        skipBlock();
    } else if (w.is("inside_vector")) {
        parseVector3();
    } else {
        fail(w.loc, "expected an object modifier or '}', found " + describe(w));
    }
    return true;
}

Object Parser::parseCsg(const Token& t, const char* type) {
    Object o = openObject(t, type, /*solid=*/true);
    for (;;) {
        const Token& k = peek();
        if (k.is("light_source")) {
            next();
            o.lights.push_back(parseLight(nullptr));
            continue;
        }
        if (isObjectKeyword(k)) {
            Object child = parseObject();
            for (Light& l : child.lights) {
                // A light inside an operand moves with it.
                l.transform(child.worldFromObject);
                o.lights.push_back(l);
            }
            child.lights.clear();
            if (!child.type.empty()) adopt(o, std::move(child), k.loc);
            continue;
        }
        break;
    }
    parseObjectModifiers(o);
    return o;
}

}  // namespace glint::pov
