// SPDX-License-Identifier: Apache-2.0
// Checks a subdivision cage before either renderer sees it: out-of-range indices, non-finite
// positions, degenerate faces and non-manifold edges would make OpenSubdiv assert or Embree
// drop patches silently, so each is an error at the file:line that wrote it.
#pragma once

#include <glint/error.h>
#include <glint/shape.h>

#include <vector>

namespace glint::shapes::subdiv {

/// Where each part of a cage was written, for messages.
struct CageLocations {
    FileLoc positions, faceSizes, indices, creases, creaseSharpness, corners, cornerSharpness,
        holes, uvs, uvIndices;
    /// Per face (a cage read from an OBJ file: the line of its "f" statement); empty for
    /// inline arrays, whose faces are reported at `indices`.
    std::vector<FileLoc> faceLines;
};

/// Throws glint::Error when the cage cannot be subdivided. `maxFaceSize` is the largest face
/// the chosen renderer takes (Embree: 15).
void checkCage(const SubdivisionCage& cage, const CageLocations& where, uint32_t maxFaceSize);

/// The face-varying uvs of a cage whose faces checkCage() has accepted: finite, one index per
/// face corner, each naming a uv.
void checkUvs(const SubdivisionCage& cage, const CageLocations& where);

}  // namespace glint::shapes::subdiv
