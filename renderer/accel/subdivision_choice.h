// SPDX-License-Identifier: Apache-2.0
// What a subdivision cage costs at the rates the camera asks for, and the choice "auto" makes
// between Embree's native surface and OpenSubdiv's uniform refinement: pure functions of the
// cage, its placements and the camera's pixel cone (no Embree call), so that tests can check
// them without building a scene.
#pragma once

#include "accel/tessellation_rate.h"

#include <glint/error.h>
#include <glint/math.h>
#include <glint/shape.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace glint::accel {

/// Embree's edge level for every entry of `indices` (the cage's faces as Embree gets them),
/// from `pixelsPerSegment` or `maxPixelError`: the finest any placement needs, one value per
/// undirected edge so that both faces dice it alike. Embree dices a face that is not a quad as
/// one quad per corner, each taking half of the level of the two cage edges it touches along
/// those edges and along the inner edges from their midpoints to the face's centre; so an edge
/// of such a face also takes twice what the inner edge from its midpoint needs.
std::vector<float> cageEdgeLevels(const SubdivisionCage& cage, const uint32_t* indices,
                                  std::span<const Transform> placements,
                                  const PixelFootprint& footprint);

/// The estimated bytes of the two ways to render a cage at the given edge levels (one per entry
/// of cage.indices), by a linear model fitted to Embree 3.13's memory monitor (README,
/// Subdivision surfaces): Embree's native surface holds 32 bytes per grid vertex and 188 per
/// patch (grids of max(opposite levels) + 1 points a side, a non-quad face's patches at half
/// its edges' levels); a triangle mesh holds 82 bytes of Embree's per triangle, plus the
/// mesh's own arrays.
struct SubdivisionCost {
    double nativeBytes = 0;
    /// The shallowest uniform level whose 2^level segments per edge reach every edge's level
    /// (0 where none up to `maxLevel` does), and its triangles' bytes.
    int level = 0;
    double refinedBytes = 0;
    uint64_t refinedTriangles = 0;
    /// The range of the edge levels, for the report.
    float minLevel = 0, maxLevel = 0;
};

SubdivisionCost subdivisionCost(const SubdivisionCage& cage, std::span<const float> levels,
                                int maxLevel);

/// What "auto" took for one shape, for `glint render`'s report and for tests.
struct SubdivisionChoice {
    FileLoc loc;
    /// OpenSubdiv's uniform refinement to cost.level; else Embree's surface at the levels.
    bool refined = false;
    SubdivisionCost cost;
};

/// One line saying which way and levels "auto" took and the estimated bytes of both ways,
/// e.g. "subdiv at s.json:3: auto took OpenSubdiv's uniform level 1 (3072 triangles, est.
/// 345 KiB; Embree's native surface at edge levels 1 to 2, est. 485 KiB)".
std::string describe(const SubdivisionChoice& choice);

/// Whether the refinement is the cheaper way: only where it exists, reaches the levels and is
/// estimated smaller. Ties go to Embree's surface, whose rate follows each edge.
inline bool refinementIsCheaper(const SubdivisionCost& cost) {
    return cost.level > 0 && cost.refinedBytes < cost.nativeBytes;
}

}  // namespace glint::accel
