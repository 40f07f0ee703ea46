// SPDX-License-Identifier: Apache-2.0
// Tangents for glTF primitives whose material has a normal map but which carry no TANGENT: the
// spec asks for MikkTSpace's, which is what the maps were baked against (Blender, Substance,
// xNormal). Made here as MikkTSpace (Morten Mikkelsen's reference mikktspace.c, its default
// 180-degree angular threshold) makes them, in double instead of float:
//
// - corners are welded by equal position, normal and uv (indexed or not), as MikkTSpace welds;
// - triangles with two equal corner positions are degenerate: left out of the grouping, their
//   corners copy the tangent of the first good corner of the same welded vertex;
// - each triangle's tangent and bitangent are dp/du and dp/dv (its equations 18 and 19) and its
//   orientation the sign of its uv area; a triangle of zero uv area (or zero dp/du or dp/dv)
//   joins any group and takes the orientation of the first group reaching it, contributing
//   nothing ("group with any");
// - around each welded vertex, triangles connected across shared edges (neighbours by welded
//   index, edges of opposite direction) with one orientation form a group; a vertex where
//   mirrored uv halves meet has two groups, and is split into one vertex per group here, as
//   exporters split MikkTSpace's per-corner output;
// - a group's tangent is the sum over its good triangles of their dp/du, made orthogonal to the
//   vertex normal and unit, weighted by the corner's angle (between the edges projected onto the
//   tangent plane), normalised; its sign is the group's orientation;
// - corners in no group keep MikkTSpace's default, (1, 0, 0) with sign -1.
//
// Simplified: MikkTSpace splits a group into subgroups whose tangents differ by more than its
// angular threshold; at the default 180 degrees that only separates tangents exactly opposite,
// which are not split here. Quads do not occur (glTF has triangles).
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <vector>

namespace glint::gltf {

struct GeneratedTangents {
    /// x, y, z, sign for each vertex: the mesh's, then the copies.
    std::vector<double> tangents;
    /// For each vertex appended (index vertexCount + k), the vertex it copies.
    std::vector<size_t> copies;
    /// The triangles' corners, renumbered where a vertex was split.
    std::vector<double> indices;
};

/// MikkTSpace's tangents of the triangles `indices` (three per triangle) over `positions` and
/// unit `normals` (three numbers per vertex) and `uvs` (two per vertex, v up as Glint's are, in
/// which a tangent's sign is +1 where the layout is not mirrored).
GeneratedTangents generateTangents(const std::vector<double>& positions,
                                   const std::vector<double>& normals,
                                   const std::vector<double>& uvs,
                                   const std::vector<double>& indices);

/// The uv set (0 or 1) the material's normal map is looked up with (its normalTexture's, else
/// KHR_materials_clearcoat's clearcoatNormalTexture's), which tangents follow; -1 without a
/// normal map or with a set Glint does not read (an error the material reports).
int normalMapUvSet(const tinygltf::Material& material);

/// Appends to `values` (`components` numbers per vertex) the copies of the vertices `copies`
/// names.
void appendCopies(std::vector<double>& values, size_t components,
                  const std::vector<size_t>& copies);

}  // namespace glint::gltf
