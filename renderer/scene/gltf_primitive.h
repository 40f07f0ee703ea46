// SPDX-License-Identifier: Apache-2.0
// One glTF mesh primitive as a Glint shape description: a `mesh` of its triangles with their
// normals, both uv sets and vertex colours, or a `subdiv` cage when its extras ask for one
// (scene/gltf_subdiv.h). The importer (scene/gltf_importer.cpp) adds it as an asset and places
// it wherever a node uses the mesh.
#pragma once

#include "scene/bounds3d.h"
#include "scene/gltf_accessor.h"
#include "scene/param_set.h"

#include <tiny_gltf.h>

#include <optional>
#include <set>
#include <string>

namespace glint::gltf {

using Box = Bounds3d;

/// What the importer reports once, after the walk, of the primitives it skipped or read in part.
struct PrimitiveNotes {
    std::set<std::string> skippedModes, morphed, subdivisionsDropping;
    size_t withoutPositions = 0;
};

/// A primitive's shape and what else the importer needs of it.
struct PrimitiveShape {
    ObjectDesc desc;
    Box bounds;
    bool subdivision = false;
    /// Whether it has TEXCOORD_1, which its material's textures may ask for.
    bool secondUvSet = false;
};

/// Primitive `primIndex` of mesh `meshIndex`; nothing for a primitive the spec says to skip
/// (no POSITION) or that Glint does not draw (points, lines, strips and fans), noted in `notes`.
/// Errors (bad accessors, counts that disagree) name the primitive's JSON pointer.
std::optional<PrimitiveShape> describePrimitive(const tinygltf::Model& model, size_t meshIndex,
                                                size_t primIndex, AccessorReader& reader,
                                                const std::string& file, const FileLoc& loc,
                                                PrimitiveNotes& notes);

/// A name for messages: the object's own in quotes, else its JSON pointer.
std::string quotedName(const std::string& name, const std::string& ptr);

}  // namespace glint::gltf
