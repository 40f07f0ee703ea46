// SPDX-License-Identifier: Apache-2.0
#include "accel/subdivision_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

namespace glint::accel {

namespace {

// Embree clamps edge levels to this.
constexpr float kMaxLevel = 4096;

// Fitted to Embree 3.13's memory monitor (acceleratorBytes) over 30 builds: closed quad, triangle
// and mixed cages of 6 to 512 faces at rates 1 to 32, within 0.7x to 1.2x of each (its
// allocator grows in blocks). Per grid vertex: the grid's points and uvs and its BVH; per patch:
// its record, leaf and half-edges.
constexpr double kBytesPerGridVertex = 32;
constexpr double kBytesPerPatch = 188;
// Embree's BVH, vertex and index buffers per triangle of OpenSubdiv's meshes (levels 1 to 4 of
// the same cages: 81 to 87, 114 on an 8-face cage's 48 triangles).
constexpr double kEmbreeBytesPerTriangle = 82;
// Outside Embree, per vertex: the mesh's position and normal, the render-space normal the
// host keeps, and a uv where the cage has them; per triangle, its indices. A closed mesh of
// quads split in two has about half as many vertices as triangles.
constexpr double kMeshBytesPerVertex = 12 + 12 + 12;
constexpr double kUvBytesPerVertex = 8;
constexpr double kMeshBytesPerTriangle = 12;

uint64_t edgeKey(uint32_t a, uint32_t b) {
    return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
}

// The segments one placement needs along a stretch from `a` to `b` (render space) whose
// surface has object-space curvature `k` and object-space length `objectLength`.
float stretchSegments(const SubdivisionCage& cage, const Vec3f& a, const Vec3f& b, float k,
                      double objectLength, const PixelFootprint& footprint) {
    if (cage.maxPixelError > 0) {
        // The curvature in render space: scaled as the stretch is (exact for a similarity, the
        // stretch's own scale otherwise).
        const double render = length(Vec3d(b - a));
        const double curvature = render > 0 ? double(k) * objectLength / render : 0;
        return autoEdgeSegments(a, b, float(curvature), footprint, cage.maxPixelError);
    }
    return edgeSegments(a, b, footprint, cage.pixelsPerSegment);
}

// Embree's own rounding of an edge level (SubdivPatch1Base): up, and at least one segment.
double discrete(float level) {
    return std::max(std::ceil(double(level)), 1.0);
}

// Points of one patch's grid: each side as fine as the finer of its two opposite edges.
double gridVertices(double l0, double l1, double l2, double l3) {
    return (std::max(l0, l2) + 1) * (std::max(l1, l3) + 1);
}

}  // namespace

std::vector<float> cageEdgeLevels(const SubdivisionCage& cage, const uint32_t* indices,
                                  std::span<const Transform> placements,
                                  const PixelFootprint& footprint) {
    // Keyed by the undirected edge: both faces of an edge read one value, so its two sides
    // are diced alike and the tessellation has no cracks.
    std::unordered_map<uint64_t, float> edgeLevel;
    size_t first = 0;
    for (uint32_t n : cage.faceSizes) {
        Vec3d centroid;
        for (uint32_t k = 0; k < n; ++k) centroid += Vec3d(cage.positions[indices[first + k]]);
        const Vec3f centre(centroid / double(n));
        for (uint32_t k = 0; k < n; ++k) {
            const uint32_t a = indices[first + k], b = indices[first + (k + 1) % n];
            // Both faces of an edge carry its curvature, the larger of theirs.
            const float curvature = cage.maxPixelError > 0 ? cage.edgeCurvature[first + k] : 0.f;
            const Vec3f oa = cage.positions[a], ob = cage.positions[b];
            const Vec3f mid = (oa + ob) * 0.5f;
            float& level = edgeLevel.try_emplace(edgeKey(a, b), 1.f).first->second;
            for (const Transform& t : placements) {
                const Vec3f pa = t.point(oa), pb = t.point(ob);
                float segments =
                    stretchSegments(cage, pa, pb, curvature, length(Vec3d(ob - oa)), footprint);
                if (n != 4)
                    // Embree gives the inner edge from this edge's midpoint half this edge's
                    // level: the edge takes twice what the inner one needs.
                    segments =
                        std::max(segments,
                                 2 * stretchSegments(cage, t.point(mid), t.point(centre), curvature,
                                                     length(Vec3d(centre - mid)), footprint));
                level = std::max(level, std::min(segments, kMaxLevel));
            }
        }
        first += n;
    }
    std::vector<float> levels(cage.indices.size());
    first = 0;
    for (uint32_t n : cage.faceSizes) {
        for (uint32_t k = 0; k < n; ++k)
            levels[first + k] =
                edgeLevel.at(edgeKey(indices[first + k], indices[first + (k + 1) % n]));
        first += n;
    }
    return levels;
}

SubdivisionCost subdivisionCost(const SubdivisionCage& cage, std::span<const float> levels,
                                int maxLevel) {
    SubdivisionCost cost;
    cost.minLevel = kMaxLevel;
    double vertices = 0, patches = 0;
    size_t first = 0;
    for (uint32_t n : cage.faceSizes) {
        const std::span<const float> face = levels.subspan(first, n);
        for (float l : face) {
            cost.minLevel = std::min(cost.minLevel, l);
            cost.maxLevel = std::max(cost.maxLevel, l);
        }
        if (n == 4) {
            vertices += gridVertices(discrete(face[0]), discrete(face[1]), discrete(face[2]),
                                     discrete(face[3]));
            patches += 1;
        } else {
            // Embree's patch i of an n-gon: half of edge i's level along edge i and the inner
            // edge from its midpoint, half of edge i-1's along the other two sides.
            for (uint32_t i = 0; i < n; ++i) {
                const double here = discrete(0.5f * face[i]);
                const double before = discrete(0.5f * face[(i + n - 1) % n]);
                vertices += gridVertices(here, here, before, before);
            }
            patches += n;
        }
        first += n;
    }
    cost.nativeBytes = kBytesPerGridVertex * vertices + kBytesPerPatch * patches;

    // 2^level segments along every cage edge (a non-quad face's quads of level 1 halve its
    // edges, so their 2^(level-1) make the same count).
    int level = 1;
    while (level <= maxLevel && std::ldexp(1.0, level) < double(cost.maxLevel)) ++level;
    if (level > maxLevel) return cost;
    std::vector<bool> hole(cage.faceSizes.size(), false);
    for (uint32_t f : cage.holes) hole[f] = true;
    // Catmull-Clark makes n quads of an n-gon (four of a quad) at level 1, four of each after.
    uint64_t quads = 0;
    for (size_t f = 0; f < cage.faceSizes.size(); ++f)
        if (!hole[f]) quads += cage.faceSizes[f];
    quads <<= 2 * (level - 1);
    cost.level = level;
    cost.refinedTriangles = 2 * quads;
    const double perVertex = kMeshBytesPerVertex + (cage.uvs.empty() ? 0 : kUvBytesPerVertex);
    cost.refinedBytes = double(cost.refinedTriangles) *
                        (kEmbreeBytesPerTriangle + kMeshBytesPerTriangle + 0.5 * perVertex);
    return cost;
}

std::string describe(const SubdivisionChoice& choice) {
    const SubdivisionCost& c = choice.cost;
    char native[128], refined[128];
    std::snprintf(native, sizeof native,
                  "Embree's native surface at edge levels %g to %g, est. %.0f KiB",
                  double(c.minLevel), double(c.maxLevel), c.nativeBytes / 1024);
    if (c.level > 0)
        std::snprintf(refined, sizeof refined,
                      "OpenSubdiv's uniform level %d (%llu triangles, est. %.0f KiB)", c.level,
                      static_cast<unsigned long long>(c.refinedTriangles), c.refinedBytes / 1024);
    else
        std::snprintf(refined, sizeof refined, "no uniform level within the memory budget");
    const std::string first = choice.refined ? refined : native;
    const std::string second = choice.refined ? native : refined;
    return "subdiv at " + choice.loc.toString() + ": auto took " + first + "; " + second;
}

}  // namespace glint::accel
