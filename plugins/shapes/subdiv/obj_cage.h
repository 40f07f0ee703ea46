// SPDX-License-Identifier: Apache-2.0
// A subdivision cage from a Wavefront OBJ file: its "v" and "f" statements. Texture coordinates
// and normals in face corners are accepted and ignored (the surface has its own normals).
#pragma once

#include "cage_check.h"

#include <glint/shape.h>

#include <string>

namespace glint::shapes::subdiv {

/// Reads positions, face sizes and indices into `cage`, and where each face was written into
/// `where`. Throws glint::Error at the file's line and column on malformed input; `paramLoc` is
/// where the file was named, for a file that cannot be opened.
void readObjCage(const std::string& path, const FileLoc& paramLoc, SubdivisionCage* cage,
                 CageLocations* where);

}  // namespace glint::shapes::subdiv
