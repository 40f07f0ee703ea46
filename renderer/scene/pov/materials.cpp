// SPDX-License-Identifier: Apache-2.0
// Textures, pigments, finishes and interiors, in POV-Ray's terms (value.h). A pigment pattern
// becomes the description of Glint's `pattern` texture; emit.cpp places it.
#include "scene/pov/parser.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace glint::pov {

namespace {

const std::set<std::string> kPatterns = {
    "checker", "hexagon",  "brick",   "gradient", "radial", "onion",   "spiral1",
    "spiral2", "leopard",  "marble",  "wood",     "agate",  "granite", "bozo",
    "spotted", "wrinkles", "crackle", "bumps",    "dents",  "ripples", "waves"};

// POV-Ray patterns the pattern texture does not have (yet): a warning, then the pigment's colour.
const std::set<std::string> kOtherPatterns = {
    "boxed",    "cylindrical", "spherical",  "planar", "cells",   "quilted",
    "mandel",   "julia",       "magnet",     "facets", "average", "tiling",
    "pavement", "square",      "triangular", "cubic",  "object"};

const std::set<std::string> kWaveTypes = {"ramp_wave",    "triangle_wave", "sine_wave",
                                          "scallop_wave", "cubic_wave",    "poly_wave"};

}  // namespace

bool Parser::isPigmentPattern(const std::string& name) {
    return kPatterns.count(name) > 0;
}

void Parser::parseTextureItems(Texture& tex, const Token& start) {
    Nest nest(*this);
    if (!start.is("texture")) {
        Token k = next();
        if (tex.map)
            fail(k.loc, "a patterned texture takes no " + k.text +
                            " of its own (give it to its textures; POV-Ray refuses it too)");
        if (k.is("pigment")) {
            tex.pigment = parsePigment(&tex.pigment);
        } else if (k.is("finish")) {
            tex.finish = parseFinish(&tex.finish);
        } else {
            tex.normal = parseNormal(tex.normal ? &*tex.normal : nullptr);
            if (!tex.normal->pattern) tex.normal.reset();
        }
        return;
    }
    // texture { [IDENT] items }
    if (std::optional<Value> v = acceptDeclared(Value::Type::Texture)) tex = *v->texture;
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        Transform t;
        if (parseTransformation(&t)) {
            tex.transform(t);
            continue;
        }
        if (k.is("pigment") || k.is("finish") || k.is("normal")) {
            Token s = k;
            parseTextureItems(tex, s);
            continue;
        }
        if (k.is("uv_mapping")) {
            // The texture's pigment, read before or after it, is looked up at the uv.
            next();
            tex.pigment.uvMapping = true;
            tex.pigment.uvFromPigment = tex.pigment.worldFromPigment;
            continue;
        }
        if (k.kind == Token::Kind::End) expected("'}'");
        if (acceptDeclaredPigment(tex)) continue;
        // A pattern with a texture_map or a list of textures (textures.cpp); material_map and
        // the rest are not yet.
        Token w = next();
        if (parsePatternedTextureItem(tex, w)) continue;
        unsupported(w.loc, "'" + w.text + "' in a texture");
        for (int depth = 0;;) {
            const Token& s = peekRaw();
            if (s.kind == Token::Kind::End) expected("'}'");
            if (s.is("}") && depth == 0) break;
            if (s.is("{")) ++depth;
            if (s.is("}")) --depth;
            advance();
        }
    }
    expect("}");
}

ObjectDesc Parser::parsePatternHead(const Token& keyword) {
    ObjectDesc pattern;
    pattern.type = "pattern";
    pattern.loc = pattern.typeLoc = keyword.loc;
    pattern.params.add("pattern", keyword.loc, ParamValue::ofString(keyword.text, keyword.loc));
    parsePatternArguments(keyword, pattern);
    return pattern;
}

void Parser::parsePatternArguments(const Token& keyword, ObjectDesc& pattern) {
    if (keyword.is("gradient")) {
        FileLoc l = peek().loc;
        Vec3d g = parseVector3();
        double a[3] = {g.x, g.y, g.z};
        pattern.params.add("gradient", keyword.loc,
                           ParamValue::ofNumbers(std::span<const double>(a, 3), l));
    }
    if (keyword.is("spiral1") || keyword.is("spiral2")) {
        FileLoc l = peek().loc;
        pattern.params.add("arms", l, ParamValue::ofNumber(parseFloat(), l));
    }
}

bool Parser::parsePatternModifier(const Token& w, ObjectDesc& pattern) {
    auto add = [&](const char* name, const FileLoc& loc, ParamValue v) {
        if (pattern.params.find(name)) fail(loc, std::string("'") + name + "' given twice");
        pattern.params.add(name, loc, std::move(v));
    };
    if (w.is("turbulence")) {
        FileLoc l = peek().loc;
        Vec3d tv = parseVector3();
        double a[3] = {tv.x, tv.y, tv.z};
        add("turbulence", l, ParamValue::ofNumbers(std::span<const double>(a, 3), l));
    } else if (w.is("octaves") || w.is("omega") || w.is("lambda") || w.is("frequency") ||
               w.is("phase") || w.is("mortar") || w.is("agate_turb") || w.is("noise_generator")) {
        FileLoc l = peek().loc;
        double v = parseFloat();
        // POV-Ray clamps octaves silently.
        if (w.is("octaves")) v = std::clamp(std::floor(v), 1.0, 10.0);
        add(w.text.c_str(), l, ParamValue::ofNumber(v, l));
    } else if (w.is("metric") || w.is("offset")) {
        FileLoc l = peek().loc;
        add(w.text.c_str(), l, ParamValue::ofNumber(parseFloat(), l));
    } else if (w.is("form")) {
        FileLoc l = peek().loc;
        Vec3d b = parseVector3();
        double a[3] = {b.x, b.y, b.z};
        add("form", l, ParamValue::ofNumbers(std::span<const double>(a, 3), l));
    } else if (w.is("solid")) {
        add("solid", w.loc, ParamValue::ofBool(true, w.loc));
    } else if (w.is("brick_size")) {
        FileLoc l = peek().loc;
        Vec3d b = parseVector3();
        double a[3] = {b.x, b.y, b.z};
        add("brick_size", l, ParamValue::ofNumbers(std::span<const double>(a, 3), l));
    } else if (kWaveTypes.count(w.text)) {
        add("wave", w.loc, ParamValue::ofString(w.text.substr(0, w.text.size() - 5), w.loc));
        if (w.is("poly_wave") && (peek().kind == Token::Kind::Number || peek().is("("))) {
            FileLoc l = peek().loc;
            add("exponent", l, ParamValue::ofNumber(parseFloat(), l));
        }
    } else {
        return false;
    }
    return true;
}

Pigment Parser::parsePigment(const Pigment* base) {
    Pigment p = base ? *base : Pigment{};
    p.loc = peek().loc;
    expect("{");
    parsePigmentBody(p, "}");
    expect("}");
    return p;
}

std::vector<MapEntry> Parser::parsePigmentMap() {
    FileLoc loc = peek().loc;
    expect("{");
    std::vector<MapEntry> map;
    bool patterned = false;
    while (accept("[")) {
        FileLoc at = peek().loc;
        if (!startsFloat()) {
            // An entry without a value (average's maps of functions, ...): the map is skipped.
            unsupported(at, "pigment_map entries without a value");
            for (int depth = 1;;) {
                const Token& s = peekRaw();
                if (s.kind == Token::Kind::End) expected("'}'");
                if (s.is("{") || s.is("["))
                    ++depth;
                else if ((s.is("}") || s.is("]")) && --depth < 0)
                    break;
                advance();
            }
            expect("}");
            return {};
        }
        double value = parseFloat();
        accept(",");
        Pigment entry;
        entry.loc = peek().loc;
        parsePigmentBody(entry, "]");
        expect("]");
        patterned = patterned || entry.pattern;
        map.push_back({value, entry.colour});
        if (map.size() > 256) fail(at, "a pigment_map has at most 256 entries");
    }
    expect("}");
    if (!patterned) return map;
    unsupported(loc, "pigment_map entries that are patterns (the pattern's default colours)");
    return {};
}

void Parser::parsePigmentBody(Pigment& p, const char* close) {
    Nest nest(*this);
    if (std::optional<Value> v = acceptDeclared(Value::Type::Pigment)) p = *v->pigment;
    ObjectDesc pattern;
    std::string patternName;
    bool patterned = false;
    std::vector<MapEntry> colourMap;
    std::vector<Colour5> blockColours;
    for (;;) {
        const Token& k = peek();
        if (k.is(close)) break;
        Transform t;
        if (parseTransformation(&t)) {
            p.worldFromPigment = t * p.worldFromPigment;
            continue;
        }
        if (k.kind == Token::Kind::End) expected(std::string("'") + close + "'");
        if (k.is("color") || k.is("colour") || k.is("rgb") || k.is("rgbf") || k.is("rgbt") ||
            k.is("rgbft") || k.is("srgb") || k.is("srgbf") || k.is("srgbt") || k.is("srgbft") ||
            k.is("<") || k.is("red") || k.is("green") || k.is("blue") || k.is("gray") ||
            k.is("grey")) {
            Colour5 c = parseColour();
            if (patterned &&
                (patternName == "checker" || patternName == "hexagon" || patternName == "brick"))
                blockColours.push_back(c);
            else
                p.colour = c;
            continue;
        }
        if (k.kind == Token::Kind::Identifier && !kPatterns.count(k.text)) {
            const Value* v = lookup(k.text);
            if (v && (v->type == Value::Type::Colour || v->type == Value::Type::Vector ||
                      v->type == Value::Type::Float)) {
                Colour5 c = parseColour();
                if (patterned && (patternName == "checker" || patternName == "hexagon" ||
                                  patternName == "brick"))
                    blockColours.push_back(c);
                else
                    p.colour = c;
                continue;
            }
            if (v && v->type == Value::Type::ColourMap) {
                next();
                colourMap = *v->colourMap;
                continue;
            }
        }
        Token w = next();
        if (kPatterns.count(w.text)) {
            patterned = true;
            pattern = parsePatternHead(w);
            patternName = w.text;
            // Block patterns take their colours right after the keyword.
            if (w.is("checker") || w.is("hexagon") || w.is("brick")) {
                for (int i = 0; i < 3; ++i) {
                    const Token& c = peek();
                    const Value* v = c.kind == Token::Kind::Identifier ? lookup(c.text) : nullptr;
                    bool isColour =
                        c.is("color") || c.is("colour") || c.is("rgb") || c.is("rgbf") ||
                        c.is("rgbt") || c.is("rgbft") || c.is("<") ||
                        (v && (v->type == Value::Type::Colour || v->type == Value::Type::Vector));
                    if (!isColour) break;
                    blockColours.push_back(parseColour());
                    accept(",");
                }
            }
        } else if (w.is("color_map") || w.is("colour_map")) {
            colourMap = parseColourMap();
        } else if (parsePatternModifier(w, pattern)) {
        } else if (kOtherPatterns.count(w.text)) {
            unsupported(w.loc, "the '" + w.text + "' pattern");
            // Its arguments (mandel's iteration count, ...) and modifiers are skipped with it.
            while (peek().kind == Token::Kind::Number) next();
        } else if (w.is("quick_color") || w.is("quick_colour")) {
            parseColour();
        } else if (w.is("pigment_map")) {
            // Entries that are plain colours are a colour map, blended the same way.
            std::vector<MapEntry> map = parsePigmentMap();
            if (!map.empty()) colourMap = std::move(map);
        } else if (w.is("image_map")) {
            patterned = true;
            pattern = parseImageMap(w);
            patternName = w.text;
        } else if (w.is("uv_mapping")) {
            p.uvMapping = true;
        } else if (w.is("warp") || w.is("density_map") || w.is("slope") || w.is("function") ||
                   w.is("pigment_pattern") || w.is("object") || w.is("average") ||
                   w.is("image_pattern")) {
            unsupported(w.loc, "'" + w.text + "' in a pigment");
            if (peek().is("{")) skipBlock();
        } else {
            fail(w.loc, "expected a colour, a pattern or a pigment modifier, found " + describe(w));
        }
    }
    // uv_mapping places the pattern by the pigment's own transformations, those read so far.
    if (p.uvMapping) p.uvFromPigment = p.worldFromPigment;
    if (patterned && patternName == "image_map") {
        // The pattern modifiers (turbulence, frequency, ...) read after the image_map are POV-Ray's
        // warps of the image's point, which the image texture does not have.
        ObjectDesc image;
        image.type = pattern.type;
        image.loc = pattern.loc;
        image.typeLoc = pattern.typeLoc;
        for (const Param& q : pattern.params.items()) {
            if (q.name == "file" || q.name == "colour_space" || q.name == "exponent" ||
                q.name == "alpha" || q.name == "once" || q.name == "projection" ||
                q.name == "filter" || q.name == "filter_all" || q.name == "transmit_all")
                image.params.add(q.name, q.nameLoc, q.value);
            else
                unsupported(q.nameLoc, "'" + q.name + "' on an image_map");
        }
        if (!colourMap.empty()) unsupported(image.loc, "a color_map with an image_map");
        p.pattern = std::make_shared<ObjectDesc>(std::move(image));
    } else if (patterned) {
        if (patternName == "checker" || patternName == "hexagon" || patternName == "brick") {
            std::vector<double> flat;
            for (const Colour5& c : blockColours)
                flat.insert(flat.end(), {c.r, c.g, c.b, c.filter, c.transmit});
            if (!flat.empty())
                pattern.params.add("colours", pattern.loc,
                                   ParamValue::ofNumbers(std::move(flat), pattern.loc));
        } else if (!colourMap.empty()) {
            addColourMap(colourMap, pattern.loc, &pattern.params);
        }
        p.pattern = std::make_shared<ObjectDesc>(std::move(pattern));
    } else if (!colourMap.empty() || !pattern.params.empty()) {
        // Modifiers for a pattern declared elsewhere (`pigment { P_WoodGrain3A color_map { M }
        // }`): the base's pattern re-opened, and what is written here replaces the base's of
        // the same name, as POV-Ray's copy of the declared pigment takes later modifiers.
        if (p.pattern && p.pattern->type == "image") {
            unsupported(p.loc, "pattern modifiers on a declared image_map");
        } else if (p.pattern) {
            ParamSet later = std::move(pattern.params);
            const Param* base = p.pattern->params.find("pattern");
            bool block = base && base->value.isString() &&
                         (base->value.string == "checker" || base->value.string == "hexagon" ||
                          base->value.string == "brick");
            if (!colourMap.empty() && block)
                unsupported(p.loc, "a color_map on a declared block pattern");
            else if (!colourMap.empty())
                addColourMap(colourMap, p.pattern->loc, &later);
            auto merged = std::make_shared<ObjectDesc>(*p.pattern);
            merged->params = ParamSet{};
            for (const Param& q : p.pattern->params.items())
                if (!later.find(q.name)) merged->params.add(q.name, q.nameLoc, q.value);
            for (const Param& q : later.items()) merged->params.add(q.name, q.nameLoc, q.value);
            p.pattern = std::move(merged);
        }
    }
}

void Parser::addColourMap(const std::vector<MapEntry>& map, const FileLoc& loc, ParamSet* params) {
    std::vector<double> flat;
    for (const MapEntry& e : map) {
        const Colour5& d = e.colour;
        flat.insert(flat.end(), {e.value, d.r, d.g, d.b, d.filter, d.transmit});
    }
    params->add("colour_map", loc, ParamValue::ofNumbers(std::move(flat), loc));
}

std::vector<MapEntry> Parser::parseColourMap() {
    expect("{");
    std::vector<MapEntry> map;
    if (peek().kind == Token::Kind::Identifier) {
        const Value* v = lookup(peek().text);
        if (v && v->type == Value::Type::ColourMap) {
            next();
            map = *v->colourMap;
        }
    }
    while (accept("[")) {
        FileLoc loc = peek().loc;
        double a = parseFloat();
        accept(",");
        if (peek().kind == Token::Kind::Number) {
            // The old form: [a b colour C1 colour C2], commas optional.
            double b = parseFloat();
            accept(",");
            Colour5 c1 = parseColour();
            accept(",");
            Colour5 c2 = parseColour();
            map.push_back({a, c1});
            map.push_back({b, c2});
        } else {
            map.push_back({a, parseColour()});
        }
        expect("]");
        if (map.size() > 256) fail(loc, "a color_map has at most 256 entries");
    }
    expect("}");
    return map;
}

Finish Parser::parseFinish(const Finish* base) {
    Finish f = base ? *base : Finish{};
    expect("{");
    if (std::optional<Value> v = acceptDeclared(Value::Type::Finish)) f = *v->finish;
    auto rgb = [&](std::array<double, 3>* out) {
        Colour5 c = parseColour();
        *out = {c.r, c.g, c.b};
    };
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("ambient")) {
            rgb(&f.ambient);
        } else if (w.is("emission")) {
            rgb(&f.emission);
        } else if (w.is("diffuse")) {
            accept("albedo");
            f.diffuse = parseFloat();
            if (accept(",")) {
                parseFloat();
                unsupported(w.loc, "diffuse's back-side value");
            }
        } else if (w.is("brilliance")) {
            f.brilliance = parseFloat();
        } else if (w.is("phong")) {
            accept("albedo");
            f.phong = parseFloat();
        } else if (w.is("phong_size")) {
            f.phongSize = parseFloat();
        } else if (w.is("specular")) {
            accept("albedo");
            f.specular = parseFloat();
        } else if (w.is("roughness")) {
            f.roughness = parseFloat();
        } else if (w.is("metallic")) {
            f.metallic = 1;
            if (startsFloat()) f.metallic = parseFloat();
        } else if (w.is("reflection")) {
            if (accept("{")) {
                std::array<double, 3> a{}, b{};
                rgb(&a);
                if (accept(",")) {
                    rgb(&b);
                    f.reflectionMin = a;
                    f.reflectionMax = b;
                } else {
                    f.reflectionMin = f.reflectionMax = a;
                }
                for (;;) {
                    if (accept("fresnel")) {
                        f.reflectionFresnel = true;
                        if (startsFloat()) f.reflectionFresnel = parseFloat() != 0;
                    } else if (accept("falloff")) {
                        f.reflectionFalloff = parseFloat();
                    } else if (accept("exponent")) {
                        f.reflectionExponent = parseFloat();
                    } else if (accept("metallic")) {
                        f.reflectionMetallic = 1;
                        if (startsFloat()) f.reflectionMetallic = parseFloat();
                    } else {
                        break;
                    }
                }
                expect("}");
            } else {
                rgb(&f.reflectionMax);
                f.reflectionMin = f.reflectionMax;
            }
        } else if (w.is("reflection_exponent")) {
            f.reflectionExponent = parseFloat();
        } else if (w.is("conserve_energy")) {
            f.conserveEnergy = true;
            if (startsFloat()) f.conserveEnergy = parseFloat() != 0;
        } else if (w.is("crand")) {
            parseFloat();
            warnOnce(w.loc, "crand is ignored (Glint's images are deterministic)");
        } else if (w.is("irid") || w.is("subsurface")) {
            unsupported(w.loc, "'" + w.text + "'");
            skipBlock();
        } else {
            fail(w.loc,
                 "expected a finish item (ambient, diffuse, phong, specular, reflection, "
                 "...) or '}', found " +
                     describe(w));
        }
    }
    expect("}");
    return f;
}

Interior Parser::parseInterior(const Interior* base) {
    Interior in = base ? *base : Interior{};
    expect("{");
    if (std::optional<Value> v = acceptDeclared(Value::Type::Interior)) in = *v->interior;
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("ior")) {
            in.ior = parseFloat();
        } else if (w.is("fade_distance")) {
            in.fadeDistance = parseFloat();
        } else if (w.is("fade_power")) {
            in.fadePower = parseFloat();
        } else if (w.is("fade_color") || w.is("fade_colour")) {
            Colour5 c = parseColour();
            in.fadeColour = {c.r, c.g, c.b};
        } else if (w.is("caustics") || w.is("dispersion") || w.is("dispersion_samples")) {
            parseFloat();
            if (!w.is("caustics")) unsupported(w.loc, "'" + w.text + "'");
        } else if (w.is("media")) {
            unsupported(w.loc, "'media'");
            skipBlock();
        } else {
            fail(w.loc,
                 "expected an interior item (ior, fade_distance, fade_power, fade_color) "
                 "or '}', found " +
                     describe(w));
        }
    }
    expect("}");
    return in;
}

Normal Parser::parseNormal(const Normal* base) {
    Nest nest(*this);
    Normal n = base ? *base : Normal{};
    n.loc = peek().loc;
    expect("{");
    if (std::optional<Value> v = acceptDeclared(Value::Type::Normal)) n = *v->normal;
    ObjectDesc pattern;
    bool patterned = false;
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        Transform t;
        if (parseTransformation(&t)) {
            n.worldFromNormal = t * n.worldFromNormal;
            continue;
        }
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (kPatterns.count(w.text)) {
            patterned = true;
            pattern = parsePatternHead(w);
            pattern.params.add("normal", w.loc, ParamValue::ofBool(true, w.loc));
            // A block pattern's normals per block (hexagon normal { } normal { } ...).
            while (peek().is("normal")) {
                unsupported(next().loc, "normals of a block pattern's blocks");
                skipBlock();
                accept(",");
            }
            // POV-Ray's optional amount after the pattern, with an optional comma before it.
            accept(",");
            if (startsFloat()) n.bumpSize = parseFloat();
        } else if (w.is("bump_size")) {
            n.bumpSize = parseFloat();
        } else if (w.is("accuracy")) {
            n.accuracy = parseFloat();
            if (!(n.accuracy > 0)) fail(w.loc, "accuracy must be positive");
        } else if (parsePatternModifier(w, pattern)) {
        } else if (kOtherPatterns.count(w.text) || w.is("quilted") || w.is("facets")) {
            unsupported(w.loc, "the '" + w.text + "' normal pattern");
            // Its arguments (mandel's iteration count, ...), then the amount after a comma.
            while (peek().kind == Token::Kind::Number) next();
            if (accept(",") || startsFloat()) parseFloat();
            patterned = false;
            n.pattern.reset();
        } else if (w.is("control0") || w.is("control1") || w.is("coords") || w.is("size")) {
            // quilted's and facets' own modifiers, which go with their pattern.
            parseFloat();
        } else if (w.is("slope_map")) {
            FileLoc l = peek().loc;
            expect("{");
            std::vector<double> flat;
            while (accept("[")) {
                // Read without comparisons: the '<' after the value opens the entry's vector.
                FileLoc vl = peek().loc;
                Value v = parseSum(false);
                if (v.type != Value::Type::Float) fail(vl, "expected a float slope_map value");
                double value = v.f;
                accept(",");
                std::array<double, 5> hs = parseVectorN(2);
                expect("]");
                flat.insert(flat.end(), {value, hs[0], hs[1]});
                if (flat.size() > 3 * 256) fail(l, "a slope_map has at most 256 entries");
            }
            expect("}");
            if (pattern.params.find("slope_map")) fail(w.loc, "'slope_map' given twice");
            pattern.params.add("slope_map", l, ParamValue::ofNumbers(std::move(flat), l));
        } else if (w.is("normal_map") || w.is("bump_map") || w.is("warp") || w.is("uv_mapping") ||
                   w.is("average") || w.is("function") || w.is("pigment_pattern") ||
                   w.is("image_pattern") || w.is("no_bump_scale") || w.is("slope") ||
                   w.is("object")) {
            unsupported(w.loc, "'" + w.text + "' in a normal");
            if (peek().is("{")) skipBlock();
            // A pattern given by a block (pigment_pattern { }, function { }) takes the amount.
            if (accept(",") || startsFloat()) parseFloat();
        } else {
            fail(w.loc, "expected a pattern, an amount or a normal modifier, found " + describe(w));
        }
    }
    expect("}");
    if (patterned) {
        n.pattern = std::make_shared<ObjectDesc>(std::move(pattern));
    } else if (!pattern.params.empty() && n.pattern) {
        // Modifiers for a normal declared elsewhere: re-open its pattern.
        auto merged = std::make_shared<ObjectDesc>(*n.pattern);
        for (const Param& q : pattern.params.items())
            if (!merged->params.find(q.name)) merged->params.add(q.name, q.nameLoc, q.value);
        n.pattern = std::move(merged);
    }
    return n;
}

std::optional<Value> Parser::acceptDeclared(Value::Type type) {
    if (peek().kind != Token::Kind::Identifier) return std::nullopt;
    const Value* v = lookup(peek().text);
    if (!v) return std::nullopt;
    if (v->type == type) {
        next();
        return *v;
    }
    if (v->type != Value::Type::Array) return std::nullopt;
    // An array's name can only start an element here: texture { Textures[i] }.
    Token name = next();
    std::shared_ptr<Array> array = v->array;
    const std::optional<Value>& element = array->at(parseIndices(*array, name));
    if (!element) fail(name.loc, "this element of '" + name.text + "' was never assigned");
    if (element->type != type)
        fail(name.loc, "this element of '" + name.text + "' is a " + typeName(element->type) +
                           ", not a " + typeName(type));
    return *element;
}

void Parser::parseMaterial(Object& o) {
    expect("{");
    if (std::optional<Value> v = acceptDeclared(Value::Type::Material)) {
        if (v->texture) o.texture = v->texture;
        if (v->interior) o.interior = v->interior;
    }
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("texture")) {
            expect("{");
            Texture tex = defaultTexture_;
            parseTextureItems(tex, w);
            o.texture = std::make_shared<Texture>(std::move(tex));
        } else if (w.is("interior")) {
            o.interior = std::make_shared<Interior>(parseInterior(o.interior.get()));
        } else {
            Transform t;
            --frames_.back().pos;
            if (!parseTransformation(&t)) {
                next();
                fail(w.loc,
                     "expected texture, interior or '}' in a material, found " + describe(w));
            }
            if (o.texture) {
                auto tex = std::make_shared<Texture>(*o.texture);
                tex->transform(t);
                o.texture = std::move(tex);
            }
        }
    }
    expect("}");
}

}  // namespace glint::pov
