// SPDX-License-Identifier: Apache-2.0
#include "accel/user_geometry.h"

#include "accel/hit_error.h"

#include <limits>

namespace glint::accel {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// SurfaceHit::settleOrigin for analytic solids: the search along the ray, classified by the
// shape's exact inside() in object space.
Vec3f settleOnSolid(const SurfaceHit& hit, const Vec3f& origin, const Vec3f& d, float reach) {
    const auto& rec = *static_cast<const GeometryRecord*>(hit.solid);
    return settleOnSide(origin, d, hit.ng, hit.pError, reach, [&](const Vec3d& p) {
        return rec.shape->inside(rec.placement.toChild(p));
    });
}

void userBounds(const RTCBoundsFunctionArguments* args) {
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    Bounds3f b = rec.shape->bounds(args->primID);
    if (!rec.placement.identity()) b = rec.placement.parentFromChild().bounds(b);
    RTCBounds* o = args->bounds_o;
    o->lower_x = b.lower.x;
    o->lower_y = b.lower.y;
    o->lower_z = b.lower.z;
    o->upper_x = b.upper.x;
    o->upper_y = b.upper.y;
    o->upper_z = b.upper.z;
}

void fillHit(RTCHit& hit, const SurfaceHit& h, unsigned primID, unsigned geomID,
             const RTCIntersectContext* context) {
    hit.Ng_x = h.ng.x;
    hit.Ng_y = h.ng.y;
    hit.Ng_z = h.ng.z;
    hit.u = h.uv.x;
    hit.v = h.uv.y;
    hit.primID = primID;
    hit.geomID = geomID;
    for (unsigned l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l) hit.instID[l] = context->instID[l];
}

// Puts the hit `h` at `t` before the geometry's filter function (rtcFilterIntersection or
// rtcFilterOcclusion), with the ray's tfar at t while it runs, as Embree does for its own
// geometry. Returns whether the filter accepted the hit: the ray then keeps tfar = t and
// `potential` is the hit in Embree's form; otherwise the ray gets its tfar back.
template <typename CallArgs>
bool filterAccepts(const CallArgs* args,
                   void (*filter)(const CallArgs*, const RTCFilterFunctionNArguments*), RTCRay& ray,
                   const SurfaceHit& h, float t, RTCHit* potential) {
    fillHit(*potential, h, args->primID, args->geomID, args->context);
    float oldTfar = ray.tfar;
    ray.tfar = t;
    int valid = -1;
    RTCFilterFunctionNArguments fargs{&valid,
                                      args->geometryUserPtr,
                                      args->context,
                                      reinterpret_cast<RTCRayN*>(&ray),
                                      reinterpret_cast<RTCHitN*>(potential),
                                      1};
    filter(args, &fargs);
    if (valid == -1) return true;
    ray.tfar = oldTfar;
    return false;
}

Ray rayOf(const RTCRay& r) {
    return {{r.org_x, r.org_y, r.org_z}, {r.dir_x, r.dir_y, r.dir_z}};
}

// Glint only issues single rays (rtcIntersect1/rtcOccluded1), so N is always 1 here.
void userIntersect(const RTCIntersectFunctionNArguments* args) {
    if (args->N != 1 || !args->valid[0]) return;
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
    ShapeHit sh;
    if (!rec.shape->intersect(args->primID, rec.placement.toChild(rayOf(rh->ray)), rh->ray.tnear,
                              rh->ray.tfar, &sh))
        return;
    SurfaceHit h = toRender(rec, sh);
    RTCHit potential;
    if (filterAccepts(args, &rtcFilterIntersection, rh->ray, h, sh.t, &potential)) {
        rh->hit = potential;
        reinterpret_cast<QueryContext*>(args->context)->userHit = h;
    }
}

void userOccluded(const RTCOccludedFunctionNArguments* args) {
    if (args->N != 1 || !args->valid[0]) return;
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto* r = reinterpret_cast<RTCRay*>(args->ray);
    Ray objRay = rec.placement.toChild(rayOf(*r));
    if (!rec.filtered) {
        if (rec.shape->occluded(args->primID, objRay, r->tnear, r->tfar)) r->tfar = -kInfinity;
        return;
    }
    // A transmissive surface lets the shadow ray through, so every crossing of this primitive
    // along the ray (both sides of a glass sphere) goes through the filter in turn.
    float tMin = r->tnear;
    for (;;) {
        ShapeHit sh;
        if (!rec.shape->intersect(args->primID, objRay, tMin, r->tfar, &sh)) return;
        if (!(sh.t > tMin)) {  // a shape that breaks its contract must not loop forever
            r->tfar = -kInfinity;
            return;
        }
        RTCHit potential;
        // The filter sees the whole hit: a material's transmission may vary over the surface.
        SurfaceHit h = toRender(rec, sh);
        auto* ctx = reinterpret_cast<QueryContext*>(args->context);
        ctx->candidate = &h;
        bool accepted = filterAccepts(args, &rtcFilterOcclusion, *r, h, sh.t, &potential);
        ctx->candidate = nullptr;
        if (accepted) {
            r->tfar = -kInfinity;
            return;
        }
        tMin = sh.t;
    }
}

}  // namespace

SurfaceHit toRender(const GeometryRecord& rec, const ShapeHit& sh) {
    const ShapeHit renderHit = rec.placement.toParent(sh);
    SurfaceHit h;
    h.t = renderHit.t;
    h.uv = renderHit.uv;
    h.dpdu = renderHit.dpdu;
    h.dpdv = renderHit.dpdv;
    h.material = rec.material;
    h.light = rec.light;
    h.p = renderHit.p;
    h.pError = addCurvatureSag(renderHit.pError, renderHit.curvatureRadius);
    h.ng = renderHit.ng;
    h.ns = renderHit.ns;
    if (rec.solid) {
        h.settleOrigin = &settleOnSolid;
        h.solid = &rec;
    }
    return h;
}

RTCGeometry newUserGeometry(RTCDevice device, uint32_t primitiveCount) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, primitiveCount);
    rtcSetGeometryBoundsFunction(g, &userBounds, nullptr);
    rtcSetGeometryIntersectFunction(g, &userIntersect);
    rtcSetGeometryOccludedFunction(g, &userOccluded);
    return g;
}

}  // namespace glint::accel
