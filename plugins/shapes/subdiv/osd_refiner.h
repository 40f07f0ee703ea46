// SPDX-License-Identifier: Apache-2.0
// OpenSubdiv Far: a cage refined uniformly to a level, every vertex of the last level moved to
// its limit position with its limit normal (Far::PrimvarRefiner::Limit), as triangles that
// Embree intersects natively.
#pragma once

#include <glint/shape.h>

#include <opensubdiv/far/topologyRefiner.h>

#include <memory>

namespace glint::shapes::subdiv {

/// OpenSubdiv's topology of `cage` (its creases, corners, holes, boundary and uv modes), not yet
/// refined; null where OpenSubdiv refuses it.
std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> makeRefiner(const SubdivisionCage& cage);

/// Each face of the cage becomes 4^level quads (a non-quad face n 4^(level-1)), each split
/// into two triangles. Holes, and with Boundary::None the faces on the boundary, are left out.
/// Errors are reported at `loc`. `level` is at least 1: the cage itself (level 0) has no
/// limit-surface vertices to speak of.
TriangleMesh refineToLimit(const SubdivisionCage& cage, int level, const FileLoc& loc);

}  // namespace glint::shapes::subdiv
