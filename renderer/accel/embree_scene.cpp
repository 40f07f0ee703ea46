// SPDX-License-Identifier: Apache-2.0
#include "accel/embree_scene.h"

#include "accel/hit_error.h"
#include "accel/scene_build.h"
#include "accel/user_geometry.h"

#include <glint/light.h>
#include <glint/material.h>
#include <glint/shape.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace glint {

namespace {

using accel::BuiltScene;
using accel::GeometryRecord;
using accel::QueryContext;

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Embree asserts (and would otherwise traverse garbage) on a ray with a NaN or infinite
// component: an integrator or camera that produces one gets a miss, not a crash.
bool isValid(const Ray& ray, float tMax) {
    float sum = ray.o.x + ray.o.y + ray.o.z + ray.d.x + ray.d.y + ray.d.z;
    return std::isfinite(sum) && tMax >= 0;  // NaN in any component makes the sum NaN
}

void initRay(RTCRay& r, const Ray& ray, float tMax) {
    r.org_x = ray.o.x;
    r.org_y = ray.o.y;
    r.org_z = ray.o.z;
    r.dir_x = ray.d.x;
    r.dir_y = ray.d.y;
    r.dir_z = ray.d.z;
    // Origins are offset off surfaces by their error bounds, so no tnear epsilon is needed.
    r.tnear = 0.f;
    r.tfar = tMax;
    r.time = 0.f;
    r.mask = 0xFFFFFFFFu;
    r.id = 0;
    r.flags = 0;
}

void initRayHit(RTCRayHit& rh, const Ray& ray, float tMax) {
    initRay(rh.ray, ray, tMax);
    rh.hit.Ng_x = rh.hit.Ng_y = rh.hit.Ng_z = 0;
    rh.hit.u = rh.hit.v = 0;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    for (unsigned& id : rh.hit.instID) id = RTC_INVALID_GEOMETRY_ID;
}

void initContext(QueryContext& ctx, const BuiltScene& built) {
    rtcInitIntersectContext(&ctx.rtc);
    ctx.records = &built.records;
}

// ---- Hit resolvers: one per NativeGeometry type ------------------------------------------------

// A hit Embree found in a record's object space, in render space: through the instance's
// placement when the record is an instance (a BVH shared between placements), as it is when not.
void placeHit(const GeometryRecord& rec, const Vec3f& p, const Vec3f& pError, const Vec3f& ng,
              const Vec3f& ns, const Vec3f& dpdu, const Vec3f& dpdv, SurfaceHit* hit) {
    if (rec.instance) {
        const Transform& renderFromObject = rec.placement.parentFromChild();
        hit->p = renderFromObject.point(p, pError, &hit->pError);
        hit->ng = normalize(renderFromObject.normal(ng));
        hit->ns = normalize(renderFromObject.normal(ns));
        hit->dpdu = renderFromObject.vector(dpdu);
        hit->dpdv = renderFromObject.vector(dpdv);
    } else {
        hit->p = p;
        hit->pError = pError;
        hit->ng = ng;
        hit->ns = ns;
        hit->dpdu = dpdu;
        hit->dpdv = dpdv;
    }
    hit->material = rec.material;
    hit->light = rec.light;
}

// dp/du and dp/dv of the triangle (p0, p1, p2) under the uvs (a, b, c) at its corners:
// p - p2 = (u - u2) dpdu + (v - v2) dpdv over the triangle, solved for dpdu and dpdv (pbrt-v4
// Triangle::InteractionFromIntersection). Texture-space-degenerate triangles get none: their
// lookups are unfiltered.
void uvTangents(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec2f& a, const Vec2f& b,
                const Vec2f& c, Vec3f* dpdu, Vec3f* dpdv) {
    Vec2f d02 = a - c, d12 = b - c;
    Vec3f p02 = p0 - p2, p12 = p1 - p2;
    float det = d02.x * d12.y - d02.y * d12.x;
    float inv = 1 / det;
    *dpdu = (p02 * d12.y - p12 * d02.y) * inv;
    *dpdv = (p12 * d02.x - p02 * d12.x) * inv;
    if (!std::isfinite(dpdu->x + dpdu->y + dpdu->z + dpdv->x + dpdv->y + dpdv->z))
        *dpdu = *dpdv = {0, 0, 0};
}

// The vertex tangents of triangle `tri` at barycentrics (b0, b1, b2), as normals are
// interpolated. A triangle's corners share a sign unless the mesh joins mirrored halves without
// splitting their vertices; the sign of the interpolated one then changes halfway, as it does
// in glTF's reference viewer, which interpolates the VEC4.
void triangleTangent(const GeometryRecord& rec, const uint32_t* tri, float b0, float b1, float b2,
                     SurfaceHit* hit) {
    const VertexTangent &t0 = rec.tangents[tri[0]], &t1 = rec.tangents[tri[1]],
                        &t2 = rec.tangents[tri[2]];
    Vec3f t = t0.direction * b0 + t1.direction * b1 + t2.direction * b2;
    float sign = t0.sign * b0 + t1.sign * b1 + t2.sign * b2 < 0 ? -1.f : 1.f;
    if (rec.instance) {
        const Transform& renderFromObject = rec.placement.parentFromChild();
        t = renderFromObject.vector(t);
        if (renderFromObject.determinant() < 0) sign = -sign;
    }
    hit->tangent = t;
    hit->tangentSign = sign;
}

// Triangles: the point is rebuilt from the barycentrics (hit_error.h), its bound grown by the
// tilt of the plane Embree tested; normals and uvs are interpolated where the mesh has them.
void resolveTriangleHit(const GeometryRecord& rec, const RTCHit& rtcHit, SurfaceHit* hit) {
    const uint32_t* tri = rec.indices + 3 * size_t(rtcHit.primID);
    const Vec3f &p0 = rec.positions[tri[0]], &p1 = rec.positions[tri[1]],
                &p2 = rec.positions[tri[2]];
    float b1 = rtcHit.u, b2 = rtcHit.v, b0 = 1 - b1 - b2;
    auto [p, pError] = accel::barycentricPoint(p0, p1, p2, b0, b1, b2);
    pError = accel::addEmbreePlaneError(pError, p0, p1, p2);
    Vec3f ng = normalize(cross(p1 - p0, p2 - p0));
    Vec3f ns = ng;
    if (rec.normals) {
        Vec3f n = rec.normals[tri[0]] * b0 + rec.normals[tri[1]] * b1 + rec.normals[tri[2]] * b2;
        float len = length(n);
        if (len > 0) {
            ns = n / len;
            // Authored normals say which side is outside; the winding may disagree.
            ng = faceForward(ng, ns);
        }
    }
    // Without uvs the parametrisation is the barycentric one: uv0 = (0, 0), uv1 = (1, 0),
    // uv2 = (0, 1).
    Vec3f dpdu = p1 - p0, dpdv = p2 - p0;
    if (rec.uvs)
        uvTangents(p0, p1, p2, rec.uvs[tri[0]], rec.uvs[tri[1]], rec.uvs[tri[2]], &dpdu, &dpdv);
    hit->uv = triangleUv(rec, rtcHit.primID, b1, b2);
    triangleColour(rec, rtcHit.primID, b1, b2, &hit->vertexColour, &hit->vertexAlpha);
    placeHit(rec, p, pError, ng, ns, dpdu, dpdv, hit);
    if (rec.tangents) triangleTangent(rec, tri, b0, b1, b2, hit);
    if (rec.uvs1) {
        const Vec2f &a = rec.uvs1[tri[0]], &b = rec.uvs1[tri[1]], &c = rec.uvs1[tri[2]];
        hit->hasUv1 = true;
        hit->uv1 = {a.x * b0 + b.x * b1 + c.x * b2, a.y * b0 + b.y * b1 + c.y * b2};
        uvTangents(p0, p1, p2, a, b, c, &hit->dpdu1, &hit->dpdv1);
        if (rec.instance) {
            const Transform& renderFromObject = rec.placement.parentFromChild();
            hit->dpdu1 = renderFromObject.vector(hit->dpdu1);
            hit->dpdv1 = renderFromObject.vector(hit->dpdv1);
        }
    }
}

// A sphere Embree intersected natively: Embree gives t and an unnormalised normal; the point is
// rebuilt from o + t d and reprojected onto the sphere in double, as the analytic sphere does,
// so both contenders report equally accurate hits.
void resolveSpherePointHit(const GeometryRecord& rec, const Ray& ray, float t, SurfaceHit* hit) {
    Vec3d c(rec.sphereCenter);
    Vec3d local = Vec3d(ray.o) + Vec3d(ray.d) * double(t) - c;
    double len = length(local);
    local =
        len > 0 ? local * (double(rec.sphereRadius) / len) : Vec3d{0, double(rec.sphereRadius), 0};
    hit->p = Vec3f(local + c);
    // As the analytic sphere: a few double roundings of |local| + |c|, then one float rounding.
    Vec3f e = abs(hit->p) * gamma(1) + Vec3f((abs(local) + abs(c)) * gammaD(8));
    hit->pError = accel::addCurvatureSag({nextFloatUp(e.x), nextFloatUp(e.y), nextFloatUp(e.z)},
                                         rec.sphereRadius);
    Vec3f n(local / double(rec.sphereRadius));
    hit->ng = hit->ns = n;
    double phi = std::atan2(double(n.z), double(n.x));
    if (phi < 0) phi += 2 * kPiD;
    // The analytic sphere's parametrisation (plugins/shapes/sphere.cpp): u = phi / 2pi,
    // v = 1 - theta / pi, with its derivatives.
    double theta = std::acos(std::clamp(double(n.y), -1.0, 1.0));
    hit->uv = {float(phi / (2 * kPiD)), float(1 - theta / kPiD)};
    double r = rec.sphereRadius, sinTheta = std::sin(theta), cosTheta = std::cos(theta);
    hit->dpdu = Vec3f(Vec3d{-local.z, 0, local.x} * (2 * kPiD));
    hit->dpdv =
        Vec3f(Vec3d{std::cos(phi) * cosTheta, -sinTheta, std::sin(phi) * cosTheta} * (-r * kPiD));
    hit->material = rec.material;
    hit->light = rec.light;
}

// `count` floats of a subdivision hit's buffer (slot 0) at Embree's (u, v), with their
// derivatives along the patch's parameters; each array holds at least 4 floats, 16-byte aligned.
void interpolateSubdivision(const GeometryRecord& rec, const RTCHit& rtcHit, RTCBufferType buffer,
                            unsigned count, float* value, float* dds, float* ddt) {
    RTCInterpolateArguments args{};
    args.geometry = rec.subdivision;
    args.primID = rtcHit.primID;
    args.u = rtcHit.u;
    args.v = rtcHit.v;
    args.bufferType = buffer;
    args.bufferSlot = 0;
    args.P = value;
    args.dPdu = dds;
    args.dPdv = ddt;
    args.valueCount = count;
    rtcInterpolate(&args);
}

// The face-varying uv of a subdivision hit at Embree's (u, v), and dp/du, dp/dv turned from
// the patch's parameters (s, t) to the uv's: dp/ds = dp/du du/ds + dp/dv dv/ds, and so for t,
// solved for dp/du and dp/dv. Where the uv map folds or is degenerate there are none (as for
// triangles: texture lookups there are unfiltered).
void subdivisionUv(const GeometryRecord& rec, const RTCHit& rtcHit, Vec2f* uv, Vec3f* dpdu,
                   Vec3f* dpdv) {
    alignas(16) float U[4], dUds[4], dUdt[4];
    interpolateSubdivision(rec, rtcHit, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE, 2, U, dUds, dUdt);
    *uv = {U[0], U[1]};
    const Vec3f dpds = *dpdu, dpdt = *dpdv;
    float det = dUds[0] * dUdt[1] - dUds[1] * dUdt[0];
    float inv = 1 / det;
    *dpdu = (dpds * dUdt[1] - dpdt * dUds[1]) * inv;
    *dpdv = (dpdt * dUds[0] - dpds * dUdt[0]) * inv;
    if (!std::isfinite(dpdu->x + dpdu->y + dpdu->z + dpdv->x + dpdv->y + dpdv->z))
        *dpdu = *dpdv = {0, 0, 0};
}

// A subdivision surface Embree tessellated itself: the point is where the ray met Embree's
// triangles, o + t d, with the bound of that (hit_error.h), so that a spawned ray clears the
// surface Embree actually intersects, and the image shows that surface's position error. The
// shading frame is the limit surface's (rtcInterpolate): its derivatives and their normal.
void resolveSubdivisionHit(const GeometryRecord& rec, const Ray& ray, const RTCRayHit& rh,
                           SurfaceHit* hit) {
    // Instanced cages are intersected in object space, where Embree's rounded ray is.
    Ray local = rec.instance ? rec.placement.toChild(ray) : ray;
    // Embree maps an instance's ray with its float transform: three more roundings.
    constexpr int kInstanceRoundings = 3;
    auto [p, pError] =
        accel::rayPoint(local.o, local.d, rh.ray.tfar, rec.instance ? kInstanceRoundings : 0);
    alignas(16) float P[4], dPdu[4], dPdv[4];
    interpolateSubdivision(rec, rh.hit, RTC_BUFFER_TYPE_VERTEX, 3, P, dPdu, dPdv);
    Vec3f dpdu{dPdu[0], dPdu[1], dPdu[2]}, dpdv{dPdv[0], dPdv[1], dPdv[2]};
    // Embree's Ng is that of the triangle it hit (object space for instances): the plane a
    // spawned ray's offset has to clear.
    Vec3f ng = normalize(Vec3f{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
    Vec3f n = cross(dpdu, dpdv);
    float len = length(n);
    // At an extraordinary vertex the derivatives can vanish: the facet's normal stands in.
    Vec3f ns = len > 0 && std::isfinite(len) ? n / len : ng;
    if (!std::isfinite(ng.x + ng.y + ng.z)) ng = ns;
    ng = faceForward(ng, ns);
    hit->uv = {rh.hit.u, rh.hit.v};
    if (rec.subdivisionUvs) subdivisionUv(rec, rh.hit, &hit->uv, &dpdu, &dpdv);
    placeHit(rec, p, pError, ng, ns, dpdu, dpdv, hit);
}

// The render-space hit of the record Embree reported, by the record's type. User geometry was
// resolved by its intersect callback already.
void resolveHit(const GeometryRecord& rec, const Ray& ray, const RTCRayHit& rh,
                const QueryContext& ctx, SurfaceHit* hit) {
    // The caller's hit may hold a previous hit's: only triangles have vertex colours, a
    // second uv set and tangents.
    hit->vertexColour = Colour(1);
    hit->vertexAlpha = 1;
    hit->hasUv1 = false;
    hit->tangent = {};
    hit->tangentSign = 0;
    switch (rec.type) {
        case NativeGeometry::Type::None:
            *hit = ctx.userHit;
            return;
        case NativeGeometry::Type::Triangles:
            resolveTriangleHit(rec, rh.hit, hit);
            return;
        case NativeGeometry::Type::SpherePoints:
            resolveSpherePointHit(rec, ray, rh.ray.tfar, hit);
            return;
        case NativeGeometry::Type::Subdivision:
            resolveSubdivisionHit(rec, ray, rh, hit);
            return;
    }
}

// ---- Shapes outside the BVH --------------------------------------------------------------------

// The closest hit on the unbounded shapes with t < tMax, in its shape's space: converted to
// render space (toRender) only once it is known that nothing in the BVH is closer.
struct UnboundedHit {
    int id = -1;  // record ID, or -1: none
    uint32_t primitive = 0;
    ShapeHit shapeHit;
};

UnboundedHit closestUnbounded(const BuiltScene& built, const Ray& ray, float tMax) {
    UnboundedHit best;
    for (unsigned id : built.unbounded) {
        const GeometryRecord& rec = *built.records[id];
        Ray objRay = rec.placement.toChild(ray);
        for (uint32_t prim = 0; prim < rec.shape->primitiveCount(); ++prim) {
            ShapeHit sh;
            if (!rec.shape->intersect(prim, objRay, 0.f, tMax, &sh)) continue;
            best = {int(id), prim, sh};
            tMax = sh.t;
        }
    }
    return best;
}

// What the unbounded shapes let through along the ray up to tMax (black when an opaque one is
// in the way); every crossing of a transmissive one attenuates.
Colour unboundedTransmittance(const BuiltScene& built, const Ray& ray, float tMax) {
    Colour through(1.f);
    for (unsigned id : built.unbounded) {
        const GeometryRecord& rec = *built.records[id];
        Ray objRay = rec.placement.toChild(ray);
        for (uint32_t prim = 0; prim < rec.shape->primitiveCount(); ++prim) {
            if (!rec.material->mayTransmit()) {
                if (rec.shape->occluded(prim, objRay, 0.f, tMax)) return Colour(0.f);
                continue;
            }
            float tMin = 0;
            ShapeHit sh;
            while (rec.shape->intersect(prim, objRay, tMin, tMax, &sh)) {
                if (!(sh.t > tMin)) return Colour(0.f);  // a shape breaking its contract
                SurfaceHit h = toRender(rec, sh);
                h.primitiveId = prim;
                through *= rec.material->shadowTransmission(h);
                if (through.isBlack()) return through;
                tMin = sh.t;
            }
        }
    }
    return through;
}

}  // namespace

// ---- Scene -------------------------------------------------------------------------------------

EmbreeScene::EmbreeScene(const SceneDescription& desc, Options options)
    : background_(desc.background), ambientLight_(desc.ambientLight) {
    for (const auto& l : desc.lights) lights_.push_back(l.get());
    for (const auto& m : desc.materials) materials_.push_back(m.get());
    auto start = std::chrono::steady_clock::now();
    int64_t bytesBefore = accel::device().bytes();
    built_ = accel::buildScene(desc, options.robust);
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    acceleratorBytes_ = accel::device().bytes() - bytesBefore;
    RTCBounds b;
    rtcGetSceneBounds(built_->scene, &b);
    // An empty scene reports inverted (or, before any geometry, undefined) bounds: keep empty.
    if (b.lower_x <= b.upper_x && b.lower_y <= b.upper_y && b.lower_z <= b.upper_z) {
        bounds_.extend({b.lower_x, b.lower_y, b.lower_z});
        bounds_.extend({b.upper_x, b.upper_y, b.upper_z});
    }
}

EmbreeScene::~EmbreeScene() = default;

std::span<const accel::SubdivisionChoice> EmbreeScene::subdivisionChoices() const {
    return built_->subdivisionChoices;
}

int EmbreeScene::sharedMeshes() const {
    return built_->sharedMeshes;
}

int EmbreeScene::instances() const {
    return built_->instances;
}

bool EmbreeScene::intersect(const Ray& ray, float tMax, SurfaceHit* hit) const {
    if (!isValid(ray, tMax)) return false;
    QueryContext ctx;
    initContext(ctx, *built_);
    // Unbounded shapes first: their hit, if any, shortens the ray Embree traverses.
    UnboundedHit unbounded = closestUnbounded(*built_, ray, tMax);
    if (unbounded.id >= 0) tMax = unbounded.shapeHit.t;
    RTCRayHit rh;
    initRayHit(rh, ray, tMax);
    rtcIntersect1(built_->scene, &ctx.rtc, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        if (unbounded.id < 0) return false;
        *hit = toRender(*built_->records[size_t(unbounded.id)], unbounded.shapeHit);
        hit->geometryId = unsigned(unbounded.id);
        hit->primitiveId = unbounded.primitive;
        return true;
    }
    // A hit inside an instance is the instance's: its record has the placement and material.
    bool instanced = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
    unsigned id = instanced ? rh.hit.instID[0] : rh.hit.geomID;
    resolveHit(*built_->records[id], ray, rh, ctx, hit);
    hit->t = rh.ray.tfar;
    hit->geometryId = id;
    hit->primitiveId = rh.hit.primID;
    return true;
}

Colour EmbreeScene::transmittance(const Ray& ray, float tMax) const {
    return transmittanceTo(ray, tMax, nullptr, LightSample::kNoPrimitive);
}

Colour EmbreeScene::transmittanceTo(const Ray& ray, float tMax, const Light* light,
                                    uint32_t primitive) const {
    if (!isValid(ray, tMax)) return Colour(0.f);
    Colour through = unboundedTransmittance(*built_, ray, tMax);
    if (through.isBlack()) return through;
    QueryContext ctx;
    initContext(ctx, *built_);
    ctx.targetLight = light;
    ctx.targetPrimitive = primitive;
    RTCRay r;
    initRay(r, ray, tMax);
    rtcOccluded1(built_->scene, &ctx.rtc, &r);
    if (r.tfar == -kInfinity) return Colour(0.f);
    return ctx.transmittance * through;
}

bool EmbreeScene::rawIntersect(const Ray& ray, float tMax) const {
    if (!isValid(ray, tMax)) return false;
    UnboundedHit unbounded = closestUnbounded(*built_, ray, tMax);
    bool hitUnbounded = unbounded.id >= 0;
    if (hitUnbounded) tMax = unbounded.shapeHit.t;
    QueryContext ctx;
    initContext(ctx, *built_);
    RTCRayHit rh;
    initRayHit(rh, ray, tMax);
    rtcIntersect1(built_->scene, &ctx.rtc, &rh);
    return hitUnbounded || rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

bool EmbreeScene::rawOccluded(const Ray& ray, float tMax) const {
    if (!isValid(ray, tMax)) return true;
    if (closestUnbounded(*built_, ray, tMax).id >= 0) return true;
    QueryContext ctx;
    initContext(ctx, *built_);
    RTCRay r;
    initRay(r, ray, tMax);
    rtcOccluded1(built_->scene, &ctx.rtc, &r);
    return r.tfar == -kInfinity;
}

}  // namespace glint
