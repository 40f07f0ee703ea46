// SPDX-License-Identifier: Apache-2.0
// A subdivision cage from a Wavefront OBJ file: its "v" and "f" statements, and its "vt" as the
// cage's face-varying uvs where the faces' corners name them (v/vt, v/vt/vn). Normals in face
// corners are accepted and ignored (the surface has its own).
#pragma once

#include "cage_check.h"

#include <glint/shape.h>

#include <string>

namespace glint::shapes::subdiv {

/// Reads positions, face sizes, indices and uvs into `cage`, and where each face was written into
/// `where`. Throws glint::Error at the file's line and column on malformed input; `paramLoc` is
/// where the file was named, for a file that cannot be opened.
void readObjCage(const std::string& path, const FileLoc& paramLoc, SubdivisionCage* cage,
                 CageLocations* where);

}  // namespace glint::shapes::subdiv
