// SPDX-License-Identifier: Apache-2.0
// glTF primitives that ask to be subdivision surfaces: `"extras": {"glint_subdiv": true}` (or an
// object of the subdiv shape's parameters) on a TRIANGLES primitive makes it a `subdiv` cage
// instead of a `mesh`. glTF has only triangles, so the cage is the triangles as given, or with
// "face_sizes" the faces those triangles fan: a face of n corners written as the n - 2
// triangles (c0, c1, c2), (c0, c2, c3), ... that any other viewer renders as its polygon.
// Vertices glTF split at uv or normal seams (equal positions) are one cage vertex again, and
// TEXCOORD_0 becomes the cage's face-varying uvs.
#pragma once

#include "scene/param_set.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace glint::gltf {

/// Whether the primitive asks for a subdivision surface: its extras' `glint_subdiv` is true or
/// an object. Throws at `ptr`/extras/glint_subdiv for any other value.
bool wantsSubdivision(const tinygltf::Primitive& prim, const std::string& file,
                      const std::string& ptr);

/// The cage of the primitive at `ptr`: `positions` (xyz), `indices` (three per triangle) and
/// `uvs` (two per vertex, already in Glint's v convention; empty without TEXCOORD_0) as read,
/// with the request's parameters, as the parameters of a `subdiv` shape. Throws at
/// `ptr`/extras/glint_subdiv/KEY for a parameter the cage cannot take.
void describeSubdivision(const tinygltf::Primitive& prim, const std::vector<double>& positions,
                         const std::vector<double>& indices, std::vector<double> uvs,
                         const std::string& file, const std::string& ptr, const FileLoc& loc,
                         ParamSet* params);

}  // namespace glint::gltf
