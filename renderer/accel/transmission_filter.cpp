// SPDX-License-Identifier: Apache-2.0
#include "accel/transmission_filter.h"

#include "accel/user_geometry.h"

#include <glint/material.h>

#include <algorithm>
#include <cmath>

namespace glint::accel {

bool CrossingRing::isRepeated(const uint32_t* indices, unsigned geomID, unsigned instID,
                              unsigned primID, float t) {
    const uint32_t* tri = indices + 3 * size_t(primID);
    int stored = std::min(count_, kRecentCrossings);
    for (int i = 0; i < stored; ++i) {
        const Crossing& c = crossings_[i];
        if (c.geomID != geomID || c.instID != instID ||
            std::abs(c.t - t) > gamma(7) * std::max(c.t, t))
            continue;
        const uint32_t* other = indices + 3 * size_t(c.primID);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                if (tri[a] == other[b]) return true;
    }
    crossings_[count_++ % kRecentCrossings] = {geomID, instID, primID, t};
    return false;
}

void transmissionFilter(const RTCFilterFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) return;
    auto* ctx = reinterpret_cast<QueryContext*>(args->context);
    // A mesh shared by several placements has one geometry; the material is the placement's.
    unsigned instance = RTCHitN_instID(args->hit, 1, 0, 0);
    const auto& rec = instance != RTC_INVALID_GEOMETRY_ID
                          ? *(*ctx->records)[instance]
                          : *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    if (rec.light && rec.light == ctx->targetLight &&
        RTCHitN_primID(args->hit, 1, 0) == ctx->targetPrimitive) {
        args->valid[0] = 0;  // the shadow ray's own end on the light
        return;
    }
    if (!rec.material->mayTransmit()) return;  // an opaque placement of a shared mesh: blocked
    if (rec.indices &&
        ctx->crossings.isRepeated(rec.indices, RTCHitN_geomID(args->hit, 1, 0), instance,
                                  RTCHitN_primID(args->hit, 1, 0), RTCRayN_tfar(args->ray, 1, 0))) {
        args->valid[0] = 0;
        return;
    }
    SurfaceHit h;
    h.uv = {RTCHitN_u(args->hit, 1, 0), RTCHitN_v(args->hit, 1, 0)};
    h.primitiveId = RTCHitN_primID(args->hit, 1, 0);
    h.material = rec.material;
    ctx->transmittance *= rec.material->shadowTransmission(h);
    if (!ctx->transmittance.isBlack()) args->valid[0] = 0;
}

}  // namespace glint::accel
