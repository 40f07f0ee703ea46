// SPDX-License-Identifier: Apache-2.0
// Shadow rays through transmissive surfaces: an Embree occlusion filter that multiplies each
// crossing's transmission into the query's transmittance and lets the ray go on. Its own file
// because counting each crossing exactly once (a ray through an edge shared by two triangles is
// reported by both) needs state of its own, the crossing ring.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>

namespace glint::accel {

/// The latest triangle crossings the filter counted along one shadow ray. Embree reports a ray
/// through an edge or vertex shared by several triangles once for each, and the surface must
/// attenuate it once; those reports come together (one leaf), so a short ring of recent
/// crossings suffices.
class CrossingRing {
  public:
    /// True when this crossing of triangle `primID` (of the mesh with `indices`) was already
    /// counted: the same mesh, a triangle sharing a vertex with one counted before, and a t equal
    /// up to the triangle test's rounding (gamma(7) t, as for hit points). Distinct surfaces (two
    /// sides of a thin pane, touching objects) share no vertex and are each counted. Records the
    /// crossing otherwise.
    bool isRepeated(const uint32_t* indices, unsigned geomID, unsigned instID, unsigned primID,
                    float t);

  private:
    struct Crossing {
        unsigned geomID, instID, primID;
        float t;
    };
    static constexpr int kRecentCrossings = 16;
    Crossing crossings_[kRecentCrossings];  // only the first `count_` (at most all) are set
    int count_ = 0;
};

/// Occlusion filter of transmissive geometry and of area lights' meshes
/// (rtcSetGeometryOccludedFilterFunction). It lets a shadow ray pass the primitive of the light
/// it is aimed at (QueryContext::targetLight); on transmissive surfaces it multiplies
/// the surface's transmission into the QueryContext's transmittance and lets the ray go on
/// unless nothing is left. Embree calls it for triangles; the user-geometry adapter offers it
/// each analytic crossing through rtcFilterOcclusion.
void transmissionFilter(const RTCFilterFunctionNArguments* args);

/// Intersection filter of triangles whose material cuts holes (Material::cutsOut) and of
/// subdivision cages with holes (GeometryRecord::holeFaces): a hit where the surface is absent
/// is rejected, and the ray goes on. The occlusion filter applies the same test first.
void cutoutFilter(const RTCFilterFunctionNArguments* args);

}  // namespace glint::accel
