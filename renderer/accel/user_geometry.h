// SPDX-License-Identifier: Apache-2.0
// The user-geometry adapter: analytic shape plugins give bounds, intersect and occluded in object
// space and never see Embree; these callbacks map rays into object space, hits back into render
// space with their error bounds, and put each hit before the geometry's filter as Embree does for
// its own geometry. Also the per-query context every Embree callback receives.
#pragma once

#include "accel/geometry_record.h"
#include "accel/transmission_filter.h"

#include <glint/scene.h>
#include <glint/shape.h>

#include <embree3/rtcore.h>

#include <cstddef>

namespace glint::accel {

/// Per-query state. It begins with Embree's context so that callbacks, which receive a pointer
/// to the context, can reach Glint's data (the Embree tutorials' pattern).
struct QueryContext {
    RTCIntersectContext rtc;
    /// Records by top-level geometry ID, for callbacks inside instances to find their instance.
    const RecordTable* records = nullptr;
    /// The closest user-geometry hit, resolved in render space by the intersect callback.
    SurfaceHit userHit;
    /// Shadow queries: what the transmissive surfaces crossed so far let through.
    Colour transmittance{1, 1, 1};
    /// Shadow queries: the user-geometry hit the occlusion filter is judging, in render space;
    /// null while it judges a hit on Embree's own geometry.
    const SurfaceHit* candidate = nullptr;
    CrossingRing crossings;
    /// Shadow queries towards an area light: the light's primitive the ray ends on, which the
    /// occlusion filter lets the ray pass (SceneView::transmittanceTo).
    const Light* targetLight = nullptr;
    uint32_t targetPrimitive = 0;
};
static_assert(offsetof(QueryContext, rtc) == 0);

/// An object-space shape hit in render space: the point's error bound is propagated through the
/// transform and grown by the surface's sag across it; hits on solids get settleOrigin.
SurfaceHit toRender(const GeometryRecord& rec, const ShapeHit& sh);

/// A user geometry of `primitiveCount` primitives whose callbacks call the shape of the record
/// attached to it as user data.
RTCGeometry newUserGeometry(RTCDevice device, uint32_t primitiveCount);

}  // namespace glint::accel
