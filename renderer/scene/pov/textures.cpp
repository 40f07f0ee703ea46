// SPDX-License-Identifier: Apache-2.0
// Layered and patterned textures: texture { } written after another, and a pattern with a
// texture_map or a list of textures, in POV-Ray 3.7's terms (value.h's Texture and TextureMap).
// What POV-Ray refuses to parse is an error here too: layering over or under a patterned
// texture, a pigment, finish or normal in one, texture_map on a block pattern.
#include "scene/pov/parser.h"

namespace glint::pov {

namespace {

// POV-Ray's blocks: checker and brick take two textures, hexagon three.
size_t blockCount(const std::string& pattern) {
    return pattern == "hexagon" ? 3 : 2;
}

// A texture's layers beyond this are refused (the `layered` material's limit).
constexpr size_t kMaxLayers = 64;

}  // namespace

Texture Parser::layerOver(Texture top, const Texture& base, const FileLoc& loc) const {
    if (base.map) fail(loc, "cannot layer over a patterned texture (POV-Ray refuses it too)");
    if (top.map)
        fail(loc, "cannot layer a patterned texture over another (POV-Ray refuses it too)");
    Texture under = base;
    under.below.clear();
    top.below.push_back(std::move(under));
    top.below.insert(top.below.end(), base.below.begin(), base.below.end());
    if (top.below.size() + 1 > kMaxLayers)
        fail(loc, "a layered texture has at most " + std::to_string(kMaxLayers) + " layers");
    return top;
}

bool Parser::acceptDeclaredPigment(Texture& tex) {
    const Token& k = peek();
    if (k.kind != Token::Kind::Identifier) return false;
    const Value* v = lookup(k.text);
    if (!v || v->type != Value::Type::Pigment) return false;
    // POV-Ray takes a declared pigment for a texture's pigment: texture { P }.
    if (tex.map) fail(k.loc, "a patterned texture takes no pigment (give it to its textures)");
    next();
    tex.pigment = *v->pigment;
    return true;
}

bool Parser::parsePatternedTextureItem(Texture& tex, const Token& w) {
    if (isPigmentPattern(w.text)) {
        if (tex.map) fail(w.loc, "a texture has one pattern");
        if (!tex.below.empty())
            fail(w.loc, "a layered texture cannot be patterned (POV-Ray refuses it too)");
        auto map = std::make_shared<TextureMap>();
        map->pattern = parsePatternHead(w);
        map->loc = w.loc;
        map->block = w.is("checker") || w.is("hexagon") || w.is("brick");
        if (map->block) {
            // The blocks' textures follow the keyword; missing ones are the default texture.
            size_t count = blockCount(w.text);
            for (size_t i = 0; i < count; ++i) {
                Texture t = defaultTexture_;
                if (peek().is("texture")) {
                    Token start = next();
                    expect("{");
                    parseTextureItems(t, start);
                    accept(",");
                }
                map->entries.push_back({double(i), std::move(t)});
            }
        }
        tex.map = std::move(map);
        return true;
    }
    if (!tex.map) return false;
    auto map = std::make_shared<TextureMap>(*tex.map);
    if (w.is("texture_map")) {
        if (map->block)
            fail(w.loc,
                 "texture_map cannot be used with a block pattern (checker, hexagon, "
                 "brick): give it one texture per block");
        parseTextureMap(*map);
    } else if (!parsePatternModifier(w, map->pattern)) {
        return false;
    }
    tex.map = std::move(map);
    return true;
}

void Parser::parseTextureMap(TextureMap& map) {
    expect("{");
    std::vector<TextureMap::Entry> entries;
    while (accept("[")) {
        FileLoc at = peek().loc;
        double value = parseFloat();
        accept(",");
        Texture t = defaultTexture_;
        parseTextureEntry(t);
        expect("]");
        if (!entries.empty() && value < entries.back().value)
            fail(at, "texture_map values must be in ascending order");
        // The pattern's transformations so far move its textures too: POV-Ray evaluates them at
        // the point the pattern's transformations took.
        t.transform(map.worldFromPattern);
        entries.push_back({value, std::move(t)});
        if (entries.size() > 256) fail(at, "a texture_map has at most 256 entries");
    }
    expect("}");
    if (entries.empty()) fail(map.loc, "a texture_map needs at least one entry");
    map.entries = std::move(entries);
}

void Parser::parseTextureEntry(Texture& tex) {
    Nest nest(*this);
    if (std::optional<Value> v = acceptDeclared(Value::Type::Texture)) tex = *v->texture;
    for (;;) {
        const Token& k = peek();
        if (k.is("]")) break;
        if (k.kind == Token::Kind::End) expected("']'");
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
        if (acceptDeclaredPigment(tex)) continue;
        Token w = next();
        if (parsePatternedTextureItem(tex, w)) continue;
        fail(w.loc,
             "expected a texture in a texture_map entry (a declared texture, pigment { }, "
             "normal { }, finish { } or a pattern), found " +
                 describe(w));
    }
}

}  // namespace glint::pov
