// SPDX-License-Identifier: Apache-2.0
// Feature-adaptive OpenSubdiv refinement as triangles: every patch of the limit surface's
// feature-adaptive table diced into the same number of segments per side, at limit positions
// with limit normals. Patches are smaller the nearer a feature (an extraordinary vertex, a
// semi-sharp crease), so the triangles are too; regular regions stay as coarse as their patches.
#pragma once

#include "limit_surface.h"

#include <glint/shape.h>

namespace glint::shapes::subdiv {

/// `segments` (1 or more) per side of every patch; where a patch meets two of the next level
/// (its transition edges) that side takes twice as many, so vertices along every shared edge
/// match and the mesh has no cracks or T-junctions.
TriangleMesh tessellatePatches(const LimitSurface& surface, int segments);

}  // namespace glint::shapes::subdiv
