// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_primitive.h"

#include "scene/gltf_load.h"
#include "scene/gltf_objects.h"
#include "scene/gltf_subdiv.h"
#include "scene/gltf_tangents.h"

#include <utility>

namespace glint::gltf {

namespace {

const char* modeName(int mode) {
    switch (mode) {
        case TINYGLTF_MODE_POINTS:
            return "POINTS";
        case TINYGLTF_MODE_LINE:
            return "LINES";
        case TINYGLTF_MODE_LINE_LOOP:
            return "LINE_LOOP";
        case TINYGLTF_MODE_LINE_STRIP:
            return "LINE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_STRIP:
            return "TRIANGLE_STRIP";
        case TINYGLTF_MODE_TRIANGLE_FAN:
            return "TRIANGLE_FAN";
        default:
            return "unknown";
    }
}

}  // namespace

std::string quotedName(const std::string& name, const std::string& ptr) {
    return name.empty() ? ptr : "'" + name + "'";
}

std::optional<PrimitiveShape> describePrimitive(const tinygltf::Model& model, size_t meshIndex,
                                                size_t primIndex, AccessorReader& reader,
                                                const std::string& file, const FileLoc& loc,
                                                PrimitiveNotes& notes) {
    const tinygltf::Mesh& mesh = model.meshes[meshIndex];
    const tinygltf::Primitive& prim = mesh.primitives[primIndex];
    std::string ptr = pointer("meshes", meshIndex) + "/primitives/" + std::to_string(primIndex);
    std::string meshName = quotedName(mesh.name, pointer("meshes", meshIndex));
    if (prim.mode != TINYGLTF_MODE_TRIANGLES) {
        notes.skippedModes.insert(modeName(prim.mode));
        return std::nullopt;
    }
    if (!prim.targets.empty()) notes.morphed.insert(meshName);
    auto attribute = [&](const char* name) {
        auto it = prim.attributes.find(name);
        return it == prim.attributes.end() ? -1 : it->second;
    };
    // Without positions the spec says to skip the primitive.
    if (attribute("POSITION") < 0) {
        ++notes.withoutPositions;
        return std::nullopt;
    }
    std::string at = ptr + "/attributes/";
    AccessorData positions =
        reader.read(attribute("POSITION"), {TINYGLTF_TYPE_VEC3}, at + "POSITION");
    size_t vertices = positions.count;
    std::vector<double> indices;
    if (prim.indices >= 0) {
        indices = reader.readIndices(prim.indices, vertices, ptr + "/indices");
    } else {
        indices.resize(vertices);
        for (size_t i = 0; i < vertices; ++i) indices[i] = double(i);
    }
    if (indices.size() % 3 != 0 || indices.empty())
        fail(file, std::to_string(indices.size()) + " vertices do not make whole triangles",
             prim.indices >= 0 ? pointer("accessors", size_t(prim.indices))
                               : pointer("accessors", size_t(attribute("POSITION"))));
    ObjectDesc desc;
    const bool subdivision = wantsSubdivision(prim, file, ptr);
    desc.type = subdivision ? "subdiv" : "mesh";
    desc.loc = desc.typeLoc = loc;
    PrimitiveShape out;
    for (size_t i = 0; i < positions.values.size(); i += 3)
        out.bounds.extend({positions.values[i], positions.values[i + 1], positions.values[i + 2]});
    auto perVertex = [&](const char* name,
                         std::initializer_list<int> types) -> std::optional<AccessorData> {
        if (attribute(name) < 0) return std::nullopt;
        AccessorData d = reader.read(attribute(name), types, at + name);
        if (d.count != vertices)
            fail(file,
                 "has " + std::to_string(d.count) + " elements, POSITION has " +
                     std::to_string(vertices),
                 at + name);
        return d;
    };
    // glTF's texture coordinates start at the image's top left, OBJ's (and Glint's) at its
    // bottom left.
    auto uvSet = [&](const char* name) {
        std::optional<AccessorData> uvs = perVertex(name, {TINYGLTF_TYPE_VEC2});
        if (uvs)
            for (size_t i = 1; i < uvs->values.size(); i += 2) uvs->values[i] = 1 - uvs->values[i];
        return uvs;
    };
    std::optional<AccessorData> uvs = uvSet("TEXCOORD_0");
    const bool secondSet = attribute("TEXCOORD_1") >= 0;
    if (subdivision) {
        if (attribute("COLOR_0") >= 0) notes.subdivisionsDropping.insert(meshName + " (COLOR_0)");
        if (secondSet) notes.subdivisionsDropping.insert(meshName + " (TEXCOORD_1)");
        // The surface has its own normals: NORMAL is not read.
        describeSubdivision(prim, positions.values, indices,
                            uvs ? std::move(uvs->values) : std::vector<double>{}, file, ptr, loc,
                            &desc.params);
    } else {
        std::optional<AccessorData> normals = perVertex("NORMAL", {TINYGLTF_TYPE_VEC3});
        std::optional<AccessorData> uvs1 = uvSet("TEXCOORD_1");
        std::optional<AccessorData> colours =
            perVertex("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4});
        std::optional<AccessorData> tangents = perVertex("TANGENT", {TINYGLTF_TYPE_VEC4});
        if (tangents && !normals) {
            // The spec: without normals the flat ones are used and the tangents ignored.
            tangents.reset();
        } else if (tangents) {
            // w is the bitangent's sign; the spec's +-1, read by its sign as viewers do.
            for (size_t i = 3; i < tangents->values.size(); i += 4)
                tangents->values[i] = tangents->values[i] < 0 ? -1 : 1;
        } else if (normals && prim.material >= 0 &&
                   size_t(prim.material) < model.materials.size()) {
            // A normal map was baked against MikkTSpace's tangents: make them.
            const int set = normalMapUvSet(model.materials[size_t(prim.material)]);
            const std::optional<AccessorData>& mapUvs = set == 1 ? uvs1 : uvs;
            if (set >= 0 && mapUvs) {
                GeneratedTangents g =
                    generateTangents(positions.values, normals->values, mapUvs->values, indices);
                appendCopies(positions.values, 3, g.copies);
                appendCopies(normals->values, 3, g.copies);
                for (std::optional<AccessorData>* a : {&uvs, &uvs1, &colours})
                    if (*a) appendCopies((*a)->values, size_t((*a)->components), g.copies);
                indices = std::move(g.indices);
                tangents = AccessorData{0, 4, std::move(g.tangents)};
            }
        }
        desc.params.add("positions", loc, ParamValue::ofNumbers(std::move(positions.values), loc));
        desc.params.add("indices", loc, ParamValue::ofNumbers(std::move(indices), loc));
        if (normals)
            desc.params.add("normals", loc, ParamValue::ofNumbers(std::move(normals->values), loc));
        if (uvs) desc.params.add("uvs", loc, ParamValue::ofNumbers(std::move(uvs->values), loc));
        if (uvs1) desc.params.add("uvs1", loc, ParamValue::ofNumbers(std::move(uvs1->values), loc));
        if (colours) addVertexColours(*colours, file, at + "COLOR_0", loc, &desc.params);
        if (tangents)
            desc.params.add("tangents", loc,
                            ParamValue::ofNumbers(std::move(tangents->values), loc));
    }
    out.desc = std::move(desc);
    out.subdivision = subdivision;
    out.secondUvSet = secondSet;
    return out;
}

}  // namespace glint::gltf
