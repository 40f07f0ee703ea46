// SPDX-License-Identifier: Apache-2.0
// The objects Glint intersects numerically: isosurface and poly/cubic/quartic/polynomial as the
// implicit shape, blob as the blob shape, bicubic_patch as the bicubic_patch shape. Each keeps
// POV-Ray's own parameters where the Glint shape has them, so the two renderers look for the same
// surface.
#include "scene/pov/param_values.h"
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace glint::pov {

namespace {

// A vector or a number the object's parameters hold (box, sphere: always given).
Vec3d vecParam(const Object& o, const char* name) {
    const std::vector<double>& n = *o.params.find(name)->value.numbers;
    return {n[0], n[1], n[2]};
}

double numberParam(const Object& o, const char* name) {
    return o.params.find(name)->value.number;
}

// Whether t maps an axis-aligned box to one (scales and translations only), for a container.
bool axisAligned(const Transform& t) {
    const Matrix4& m = t.matrix();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (r != c && m.m[r][c] != 0) return false;
    return true;
}

// Whether t keeps spheres spheres (a rotation, a uniform scale, a translation), and its scale.
bool similarity(const Transform& t, double* scale) {
    const Matrix4& m = t.matrix();
    Vec3d cols[3];
    for (int c = 0; c < 3; ++c) cols[c] = {m.m[0][c], m.m[1][c], m.m[2][c]};
    double l0 = std::sqrt(dot(cols[0], cols[0]));
    for (int c = 0; c < 3; ++c) {
        double l = std::sqrt(dot(cols[c], cols[c]));
        // Lengths and right angles equal to rounding: rotate's matrices are rounded.
        if (std::abs(l - l0) > 8 * 1.1102230246251565e-16 * l0) return false;
        for (int d = c + 1; d < 3; ++d)
            if (std::abs(dot(cols[c], cols[d])) > 8 * 1.1102230246251565e-16 * l0 * l0)
                return false;
    }
    *scale = l0;
    return true;
}

}  // namespace

// ---- isosurface --------------------------------------------------------------------------------

Object Parser::parseIsosurface(const Token& t) {
    Object o = openObject(t, "implicit", /*solid=*/true);
    std::shared_ptr<Function> fn;
    auto num = [&](const char* name) {
        Token w = next();
        FileLoc l = peek().loc;
        o.params.add(name, w.loc, number(parseFloat(), l));
    };
    for (;;) {
        const Token& k = peek();
        if (k.is("function")) {
            Token w = next();
            expect("{");
            fn = std::make_shared<Function>();
            fn->loc = w.loc;
            parseFunctionBody({{"x", "x"}, {"y", "y"}, {"z", "z"}}, fn.get());
        } else if (k.is("contained_by")) {
            Token w = next();
            expect("{");
            if (!peek().is("box") && !peek().is("sphere")) expected("a box or a sphere");
            Object c = parseObject();
            expect("}");
            if (c.type.empty()) fail(w.loc, "contained_by's box has no volume");
            if (!c.worldFromObject.isIdentity() && !axisAligned(c.worldFromObject))
                fail(w.loc, "contained_by's box or sphere cannot be rotated");
            if (c.type == "box") {
                Vec3d lo = c.worldFromObject.point(vecParam(c, "min"));
                Vec3d hi = c.worldFromObject.point(vecParam(c, "max"));
                o.params.add("contained_by", w.loc, ParamValue::ofString("box", w.loc));
                o.params.add(
                    "container_min", w.loc,
                    vec3({std::min(lo.x, hi.x), std::min(lo.y, hi.y), std::min(lo.z, hi.z)},
                         w.loc));
                o.params.add(
                    "container_max", w.loc,
                    vec3({std::max(lo.x, hi.x), std::max(lo.y, hi.y), std::max(lo.z, hi.z)},
                         w.loc));
            } else {
                double s;
                if (!similarity(c.worldFromObject, &s))
                    fail(w.loc, "contained_by's sphere must be scaled uniformly");
                o.params.add("contained_by", w.loc, ParamValue::ofString("sphere", w.loc));
                o.params.add("container_center", w.loc,
                             vec3(c.worldFromObject.point(vecParam(c, "center")), w.loc));
                o.params.add("container_radius", w.loc,
                             number(s * numberParam(c, "radius"), w.loc));
            }
        } else if (k.is("threshold")) {
            num("threshold");
        } else if (k.is("accuracy")) {
            num("accuracy");
        } else if (k.is("max_gradient")) {
            num("max_gradient");
        } else if (k.is("max_trace")) {
            num("max_trace");
        } else if (k.is("all_intersections")) {
            Token w = next();
            o.params.add("max_trace", w.loc, number(0, w.loc));
        } else if (k.is("evaluate")) {
            Token w = next();
            unsupported(w.loc, "isosurface's 'evaluate' (max_gradient is used as given)");
            parseFloat();
            accept(",");
            parseFloat();
            accept(",");
            parseFloat();
        } else if (k.is("open")) {
            Token w = next();
            o.params.add("open", w.loc, ParamValue::ofBool(true, w.loc));
            o.solid = false;
        } else if (!parseObjectModifier(o)) {
            break;
        }
    }
    expect("}");
    if (!fn) fail(t.loc, "an isosurface needs a function { }");
    if (!fn->unsupported.empty()) {
        unsupported(t.loc, fn->unsupported + " in an isosurface");
        o.type.clear();
        return o;
    }
    o.params.add("expression", fn->loc, ParamValue::ofString(fn->body, fn->loc));
    std::vector<ParamValue> decls;
    for (const std::string& d : functionDeclarations(*fn))
        decls.push_back(ParamValue::ofString(d, fn->loc));
    if (!decls.empty()) o.params.add("functions", fn->loc, ParamValue::ofList(decls, fn->loc));
    return o;
}

// ---- blob --------------------------------------------------------------------------------------

Object Parser::parseBlob(const Token& t) {
    Object o = openObject(t, "blob", /*solid=*/true);
    struct Component {
        Vec3d a, b;  // sphere: centre (a); cylinder: its ends
        double radius = 0, strength = 0;
        bool cylinder = false;
        Transform blobFromComponent;
        FileLoc loc;
    };
    std::vector<Component> parts;
    double threshold = 1;  // POV-Ray's default
    FileLoc thresholdLoc = t.loc;
    auto componentEnd = [&](Component& c) {
        accept(",");
        accept("strength");
        c.strength = parseFloat();
        // A component's own modifiers: transformations, and textures Glint cannot give one
        // component of a surface.
        for (;;) {
            Transform tr;
            if (parseTransformation(&tr)) {
                c.blobFromComponent = tr * c.blobFromComponent;
                continue;
            }
            const Token& m = peek();
            if (m.is("texture") || m.is("pigment") || m.is("finish") || m.is("normal")) {
                Token w = next();
                unsupported(w.loc, "textures of blob components (the blob's own is used)");
                skipBlock();
                continue;
            }
            break;
        }
        expect("}");
    };
    for (;;) {
        const Token& k = peek();
        if (k.is("threshold")) {
            next();
            thresholdLoc = peek().loc;
            threshold = parseFloat();
        } else if (k.is("sphere")) {
            Component c;
            c.loc = next().loc;
            expect("{");
            c.a = parseVector3();
            accept(",");
            c.radius = parseFloat();
            componentEnd(c);
            parts.push_back(c);
        } else if (k.is("cylinder")) {
            Component c;
            c.loc = next().loc;
            c.cylinder = true;
            expect("{");
            c.a = parseVector3();
            accept(",");
            c.b = parseVector3();
            accept(",");
            c.radius = parseFloat();
            componentEnd(c);
            parts.push_back(c);
        } else if (k.is("component")) {
            // POV-Ray 3.0's form: strength, radius, centre.
            Component c;
            c.loc = next().loc;
            c.strength = parseFloat();
            accept(",");
            c.radius = parseFloat();
            accept(",");
            c.a = parseVector3();
            parts.push_back(c);
        } else if (k.is("hierarchy")) {
            // POV-Ray's bounding hierarchy over the components: Glint bounds the blob whole.
            next();
            if (startsFloat()) parseFloat();
        } else if (!parseObjectModifier(o)) {
            break;
        }
    }
    expect("}");
    if (parts.empty()) fail(t.loc, "a blob needs at least one component");
    if (!(threshold > 0)) fail(thresholdLoc, "a blob's threshold must be positive");
    o.params.add("threshold", thresholdLoc, number(threshold, thresholdLoc));
    // The blob shape takes each kind of component as parallel arrays, and their transforms
    // (the images of the component's axes and origin) only when one of them has one.
    for (bool cylinders : {false, true}) {
        std::vector<double> a, b, radii, strengths, transforms;
        bool transformed = false;
        for (const Component& c : parts) {
            if (c.cylinder != cylinders) continue;
            if (!(c.radius > 0)) fail(c.loc, "a blob component's radius must be positive");
            if (cylinders && !(dot(c.b - c.a, c.b - c.a) > 0))
                fail(c.loc, "a blob cylinder's ends must differ");
            a.insert(a.end(), {c.a.x, c.a.y, c.a.z});
            b.insert(b.end(), {c.b.x, c.b.y, c.b.z});
            radii.push_back(c.radius);
            strengths.push_back(c.strength);
            const Matrix4 m = c.blobFromComponent.matrix();
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 3; ++row) {
                    transforms.push_back(m.m[row][col]);
                    transformed = transformed || m.m[row][col] != (row == col ? 1 : 0);
                }
        }
        if (radii.empty()) continue;
        auto add = [&](const char* name, std::vector<double> values) {
            o.params.add(name, t.loc, ParamValue::ofNumbers(std::move(values), t.loc));
        };
        add(cylinders ? "cylinder_starts" : "centers", std::move(a));
        if (cylinders) add("cylinder_ends", std::move(b));
        add(cylinders ? "cylinder_radii" : "radii", std::move(radii));
        add(cylinders ? "cylinder_strengths" : "strengths", std::move(strengths));
        if (transformed)
            add(cylinders ? "cylinder_transforms" : "sphere_transforms", std::move(transforms));
    }
    return o;
}

// ---- poly, cubic, quartic, polynomial ----------------------------------------------------------

Object Parser::parsePoly(const Token& t) {
    Object o = openObject(t, "implicit", /*solid=*/true);
    o.unbounded = true;
    int order = t.is("cubic") ? 3 : t.is("quartic") ? 4 : 0;
    FileLoc loc = peek().loc;
    if (order == 0) {
        // "poly { 4 <...> }": the order ends before the '<', which is no comparison.
        Value v = parseSum(false);
        if (v.type != Value::Type::Float) fail(loc, "a " + t.text + "'s order must be a float");
        double n = v.f;
        if (!(n >= 2 && n <= 16 && n == std::floor(n)))
            fail(loc, "a " + t.text + "'s order must be a whole number from 2 to 16 (Glint's " +
                          "polynomial surfaces)");
        order = int(n);
        accept(",");
    }
    // POV-Ray's term order: x's power falling from the order, then y's, then z's, each
    // term's total at most the order.
    std::vector<std::array<int, 3>> terms;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) terms.push_back({i, j, k});
    std::vector<double> coeffs(terms.size(), 0);
    if (t.is("polynomial")) {
        // xyz(i, j, k): coefficient, ...
        while (peek().is("xyz")) {
            Token w = next();
            expect("(");
            int e[3];
            for (int& v : e) {
                if (&v != e) expect(",");
                FileLoc l = peek().loc;
                double d = parseFloat();
                if (!(d >= 0 && d == std::floor(d))) fail(l, "xyz's exponents must be whole");
                v = truncateTo<int>(d);
            }
            expect(")");
            expect(":");
            double c = parseFloat();
            accept(",");
            auto it = std::find(terms.begin(), terms.end(), std::array<int, 3>{e[0], e[1], e[2]});
            if (it == terms.end())
                fail(w.loc,
                     "this term's degree exceeds the polynomial's order " + std::to_string(order));
            coeffs[size_t(it - terms.begin())] = c;
        }
    } else {
        expect("<");
        size_t read = 0;
        for (; read < terms.size() && !(read && peek().is(">")); ++read) {
            // Commas are optional: shipped scenes leave them out at the ends of rows.
            if (read) accept(",");
            FileLoc l = peek().loc;
            Value c = parseConditional(true);
            if (c.type != Value::Type::Float)
                fail(l, "a " + t.text + " needs " + std::to_string(terms.size()) + " floats");
            coeffs[read] = c.f;
        }
        if (read < terms.size() || !peek().is(">"))
            fail(peek().loc, "a " + t.text + " of order " + std::to_string(order) + " needs " +
                                 std::to_string(terms.size()) + " coefficients");
        expect(">");
    }
    std::string expr;
    for (size_t i = 0; i < terms.size(); ++i) {
        if (coeffs[i] == 0) continue;
        std::string term = functionNumber(coeffs[i]);
        const char* vars[3] = {"x", "y", "z"};
        for (int v = 0; v < 3; ++v)
            if (terms[i][size_t(v)] > 0)
                term += cat("*", vars[v], "^", std::to_string(terms[i][size_t(v)]));
        expr += cat(expr.empty() ? "" : " + ", term);
    }
    if (expr.empty()) fail(loc, "every coefficient of this " + t.text + " is zero");
    o.params.add("expression", loc, ParamValue::ofString(expr, loc));
    // POV-Ray's sturm is its exact root finder; Glint's polynomial method is exact always.
    o.params.add("method", t.loc, ParamValue::ofString("polynomial", t.loc));
    while (parseObjectModifier(o)) {
    }
    expect("}");
    if (o.unbounded) {
        // POV-Ray's poly is unbounded; Glint's implicit lives in a box: a large one, the
        // quadric's, with no caps (closed only as a CSG operand, emit.cpp).
        o.params.add("container_min", t.loc, vec3({-1e6, -1e6, -1e6}, t.loc));
        o.params.add("container_max", t.loc, vec3({1e6, 1e6, 1e6}, t.loc));
        o.params.add("open", t.loc, ParamValue::ofBool(true, t.loc));
        o.unbounded = false;
    }
    return o;
}

bool Parser::polyContainer(Object& o, const Object& bound, bool clip) {
    if (bound.type != "box" && bound.type != "sphere") return false;
    // The bound in the poly's own axes.
    Transform objectFromBound = o.worldFromObject.inverse() * bound.worldFromObject;
    const FileLoc& l = bound.loc;
    if (bound.type == "box") {
        if (!axisAligned(objectFromBound)) return false;
        Vec3d a = objectFromBound.point(vecParam(bound, "min"));
        Vec3d b = objectFromBound.point(vecParam(bound, "max"));
        o.params.add("container_min", l,
                     vec3({std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)}, l));
        o.params.add("container_max", l,
                     vec3({std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}, l));
    } else {
        double s;
        if (!similarity(objectFromBound, &s)) return false;
        o.params.add("contained_by", l, ParamValue::ofString("sphere", l));
        o.params.add("container_center", l,
                     vec3(objectFromBound.point(vecParam(bound, "center")), l));
        o.params.add("container_radius", l, number(s * numberParam(bound, "radius"), l));
    }
    // Clipped, the surface ends at the bound with no caps, so it is no solid; bounded, it
    // is a solid that the bound closes where it cuts it (emit.cpp leaves it open unless it
    // is a CSG operand).
    o.params.add("open", l, ParamValue::ofBool(true, l));
    if (clip) o.solid = false;
    o.unbounded = false;
    return true;
}

// ---- bicubic_patch -----------------------------------------------------------------------------

Object Parser::parseSuperellipsoid(const Token& t) {
    // (|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) = 1, POV-Ray's superellipsoid, as the implicit's
    // built-in of that formula: inside the unit cube, which it touches only where it is flat.
    Object o = openObject(t, "implicit", /*solid=*/true);
    FileLoc l = peek().loc;
    std::array<double, 5> en = parseVectorN(2);
    if (!(en[0] > 0 && en[1] > 0)) fail(l, "a superellipsoid's exponents must be positive");
    const double exponents[2] = {en[0], en[1]};
    o.params.add("builtin", t.loc, ParamValue::ofString("superellipsoid", t.loc));
    o.params.add("exponents", l, ParamValue::ofNumbers(std::span<const double>(exponents, 2), l));
    parseObjectModifiers(o);
    return o;
}

Object Parser::parseBicubicPatch(const Token& t) {
    Object o = openObject(t, "bicubic_patch", /*solid=*/false);
    // The settings' values end before a '<': "v_steps 4 <0, 0, 0>" is a setting and the
    // first point, not a comparison.
    auto setting = [&] {
        FileLoc l = peek().loc;
        Value v = parseSum(false);
        if (v.type != Value::Type::Float) fail(l, "expected a float");
        return v.f;
    };
    // POV-Ray's type (0 or 1) trades memory for speed in its own subdivision; Glint's
    // intersection (Newton's method on the patch, seeded from its subdivision hierarchy)
    // takes flatness, u_steps and v_steps as that hierarchy's settings.
    for (;;) {
        const Token& k = peek();
        if (k.is("type")) {
            next();
            FileLoc l = peek().loc;
            double ty = setting();
            if (ty != 0 && ty != 1) fail(l, "a bicubic_patch's type must be 0 or 1");
        } else if (k.is("flatness")) {
            Token w = next();
            FileLoc l = peek().loc;
            o.params.add("flatness", w.loc, number(std::max(0.0, setting()), l));
        } else if (k.is("u_steps") || k.is("v_steps")) {
            Token w = next();
            FileLoc l = peek().loc;
            double n = setting();
            if (!(n >= 0 && n == std::floor(n)))
                fail(l, "'" + w.text + "' must be a whole number of at least 0");
            if (n > 10) {
                warnOnce(l, "bicubic_patch steps above 10 are taken as 10 (Glint's limit)");
                n = 10;
            }
            o.params.add(w.text, w.loc, number(n, l));
        } else {
            break;
        }
        accept(",");
    }
    FileLoc loc = peek().loc;
    std::vector<double> points;
    for (int i = 0; i < 16; ++i) {
        if (i) accept(",");
        Vec3d p = parseVector3();
        points.insert(points.end(), {p.x, p.y, p.z});
    }
    o.params.add("points", loc, ParamValue::ofNumbers(std::move(points), loc));
    if (peek().is("uv_vectors")) {
        Token w = next();
        unsupported(w.loc, "bicubic_patch's uv_vectors (Glint's uv is the patch's own)");
        for (int i = 0; i < 4; ++i) {
            if (i) accept(",");
            parseVectorN(2);
        }
    }
    parseObjectModifiers(o);
    return o;
}

}  // namespace glint::pov
