// SPDX-License-Identifier: Apache-2.0
#include "accel/transmission_filter.h"

#include "accel/user_geometry.h"

#include <glint/material.h>

#include <algorithm>
#include <cmath>
#include <cstring>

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

namespace {

// The record of the placement a filter call is about: a mesh shared by several placements has
// one geometry, and the material is the placement's.
const GeometryRecord& recordOf(const RTCFilterFunctionNArguments* args) {
    auto* ctx = reinterpret_cast<QueryContext*>(args->context);
    unsigned instance = RTCHitN_instID(args->hit, 1, 0, 0);
    return instance != RTC_INVALID_GEOMETRY_ID
               ? *(*ctx->records)[instance]
               : *static_cast<const GeometryRecord*>(args->geometryUserPtr);
}

uint32_t floatBits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return u;
}

// A uniform number in [0, 1) fixed by the ray and the hit (a hash of their bits), so that a
// partly transparent surface lets the same rays through on every thread.
float hitHash(const RTCFilterFunctionNArguments* args) {
    uint64_t h = 0x9e3779b97f4a7c15ull;
    auto mix = [&h](uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h *= 0xff51afd7ed558ccdull;
        h ^= h >> 33;
    };
    mix(RTCHitN_primID(args->hit, 1, 0));
    mix(RTCHitN_geomID(args->hit, 1, 0));
    mix(floatBits(RTCHitN_u(args->hit, 1, 0)) | uint64_t(floatBits(RTCHitN_v(args->hit, 1, 0)))
                                                    << 32);
    mix(floatBits(RTCRayN_dir_x(args->ray, 1, 0)) |
        uint64_t(floatBits(RTCRayN_dir_y(args->ray, 1, 0))) << 32);
    mix(floatBits(RTCRayN_dir_z(args->ray, 1, 0)) |
        uint64_t(floatBits(RTCRayN_org_x(args->ray, 1, 0))) << 32);
    return float(h >> 40) * 0x1p-24f;
}

// Whether the surface at this hit is cut away: a hole of a subdivision cage, or where its
// material cuts it out.
bool isCutOut(const RTCFilterFunctionNArguments* args, const GeometryRecord& rec) {
    if (!rec.holeFaces.empty()) return rec.holeFaces[RTCHitN_primID(args->hit, 1, 0)];
    if (!rec.cutout || !rec.material->hasCutouts() || !rec.indices) return false;
    SurfaceHit h;
    h.primitiveId = RTCHitN_primID(args->hit, 1, 0);
    const float b1 = RTCHitN_u(args->hit, 1, 0), b2 = RTCHitN_v(args->hit, 1, 0);
    h.uv = triangleUv(rec, h.primitiveId, b1, b2);
    triangleColour(rec, h.primitiveId, b1, b2, &h.vertexColour, &h.vertexAlpha);
    if (rec.uvs1) {
        const uint32_t* tri = rec.indices + 3 * size_t(h.primitiveId);
        const Vec2f &a = rec.uvs1[tri[0]], &b = rec.uvs1[tri[1]], &c = rec.uvs1[tri[2]];
        const float b0 = 1 - b1 - b2;
        h.hasUv1 = true;
        h.uv1 = {a.x * b0 + b.x * b1 + c.x * b2, a.y * b0 + b.y * b1 + c.y * b2};
    }
    h.ng = normalize(Vec3f(RTCHitN_Ng_x(args->hit, 1, 0), RTCHitN_Ng_y(args->hit, 1, 0),
                           RTCHitN_Ng_z(args->hit, 1, 0)));
    h.material = rec.material;
    return rec.material->cutsOut(h, hitHash(args));
}

}  // namespace

void cutoutFilter(const RTCFilterFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) return;
    if (isCutOut(args, recordOf(args))) args->valid[0] = 0;
}

void transmissionFilter(const RTCFilterFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) return;
    auto* ctx = reinterpret_cast<QueryContext*>(args->context);
    const GeometryRecord& rec = recordOf(args);
    unsigned instance = RTCHitN_instID(args->hit, 1, 0, 0);
    if (!rec.castsShadows) {
        args->valid[0] = 0;  // no_shadow: invisible to shadow rays
        return;
    }
    if (isCutOut(args, rec)) {
        args->valid[0] = 0;  // no surface here: the shadow ray goes on
        return;
    }
    if (rec.light && rec.light == ctx->targetLight &&
        RTCHitN_primID(args->hit, 1, 0) == ctx->targetPrimitive) {
        args->valid[0] = 0;  // the shadow ray's own end on the light
        return;
    }
    // An opaque placement of a shared mesh (or a cage filtered only for its holes): blocked.
    if (!rec.material || !rec.material->mayTransmit()) return;
    if (rec.indices &&
        ctx->crossings.isRepeated(rec.indices, RTCHitN_geomID(args->hit, 1, 0), instance,
                                  RTCHitN_primID(args->hit, 1, 0), RTCRayN_tfar(args->ray, 1, 0))) {
        args->valid[0] = 0;
        return;
    }
    // A shape's hit comes whole from its occlusion callback; on Embree's own geometry the point
    // is the ray's at the hit, in the instance's space when the hit is inside one. Materials
    // whose transmission varies over the surface (a patterned pigment's filter, a projected
    // image) read it there.
    SurfaceHit h;
    if (ctx->candidate) {
        h = *ctx->candidate;
    } else {
        h.t = RTCRayN_tfar(args->ray, 1, 0);
        Vec3f o(RTCRayN_org_x(args->ray, 1, 0), RTCRayN_org_y(args->ray, 1, 0),
                RTCRayN_org_z(args->ray, 1, 0));
        Vec3f d(RTCRayN_dir_x(args->ray, 1, 0), RTCRayN_dir_y(args->ray, 1, 0),
                RTCRayN_dir_z(args->ray, 1, 0));
        Vec3f p = o + d * h.t;
        h.p = instance != RTC_INVALID_GEOMETRY_ID ? rec.placement.parentFromChild().point(p) : p;
    }
    h.uv = {RTCHitN_u(args->hit, 1, 0), RTCHitN_v(args->hit, 1, 0)};
    h.primitiveId = RTCHitN_primID(args->hit, 1, 0);
    h.material = rec.material;
    ctx->transmittance *= rec.material->shadowTransmission(h);
    if (!ctx->transmittance.isBlack()) args->valid[0] = 0;
}

}  // namespace glint::accel
