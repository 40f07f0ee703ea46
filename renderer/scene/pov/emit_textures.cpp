// SPDX-License-Identifier: Apache-2.0
// Materials for textures: a plain one is a `classic` material (emit.cpp's classicFor), a layered
// one a `layered` material over one classic per layer, a patterned one a `blend` over one material
// per entry, its pattern a `pattern` texture whose colours are the entries' indices, so that the
// pattern's own colour-map lookup weighs the entries as POV-Ray's Search_Blend_Map does.
#include "scene/pov/param_values.h"
#include "scene/pov/parser.h"

#include <vector>

namespace glint::pov {

std::string Parser::materialFor(const Texture* tex, const Interior* interior,
                                const Transform& worldFromPigment, const FileLoc& loc) {
    if (tex && (tex->map || !tex->below.empty()))
        return compositeFor(*tex, interior, worldFromPigment, loc);
    return classicFor(tex, interior, worldFromPigment, loc);
}

std::string Parser::compositeFor(const Texture& t, const Interior* interior,
                                 const Transform& worldFromPigment, const FileLoc& loc) {
    auto k = std::make_tuple(&t, interior, "composite " + transformKey(worldFromPigment));
    if (auto it = materials_.find(k); it != materials_.end()) return it->second;
    // What the texture was applied to places it; its layers and entries sit under the same
    // transformations, after their own.
    Transform worldFromParent = worldFromPigment * t.pigment.worldFromPigment.inverse();
    ObjectDesc m;
    m.loc = m.typeLoc = t.map ? t.map->loc : (t.pigment.loc.file.empty() ? loc : t.pigment.loc);
    const FileLoc& l = m.loc;
    std::vector<ParamValue> parts;
    if (!t.map) {
        m.type = "layered";
        parts.push_back(ParamValue::ofString(classicFor(&t, interior, worldFromPigment, loc), l));
        for (const Texture& layer : t.below)
            parts.push_back(ParamValue::ofString(
                classicFor(&layer, interior, worldFromParent * layer.pigment.worldFromPigment, loc),
                l));
        m.params.add("layers", l, ParamValue::ofList(std::move(parts), l));
    } else {
        const TextureMap& map = *t.map;
        m.type = "blend";
        for (const TextureMap::Entry& e : map.entries)
            parts.push_back(ParamValue::ofString(
                materialFor(&e.texture, interior,
                            worldFromParent * e.texture.pigment.worldFromPigment, loc),
                l));
        m.params.add("materials", l, ParamValue::ofList(std::move(parts), l));
        // The index of entry i is grey i: between two entries the pattern's map gives i plus
        // the fraction of the way to the next.
        ObjectDesc index = map.pattern;
        const FileLoc& pl = index.loc;
        std::vector<double> flat;
        for (size_t i = 0; i < map.entries.size(); ++i) {
            auto v = double(i);
            if (map.block)
                flat.insert(flat.end(), {v, v, v, 0, 0});
            else
                flat.insert(flat.end(), {map.entries[i].value, v, v, v, 0, 0});
        }
        index.params.add(map.block ? "colours" : "colour_map", pl,
                         ParamValue::ofNumbers(std::move(flat), pl));
        index.params.add("transform", pl,
                         ParamValue::ofTransform(worldFromParent * map.worldFromPattern, pl));
        m.params.add("index", l, ParamValue::ofObject(std::move(index), l));
    }
    std::string name = "pov#" + std::to_string(++materialCount_);
    builder_.addMaterial(name, l, std::move(m));
    materials_[k] = name;
    return name;
}

}  // namespace glint::pov
