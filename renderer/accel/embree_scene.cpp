// SPDX-License-Identifier: Apache-2.0
#include "accel/embree_scene.h"

#include <glint/light.h>
#include <glint/material.h>
#include <glint/shape.h>

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>

namespace glint {

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// ---- Device --------------------------------------------------------------------------------

struct Device {
    RTCDevice handle = nullptr;
    std::atomic<int64_t> bytes{0};
    std::mutex errorMutex;
    std::string lastError;

    Device() {
        handle = rtcNewDevice(nullptr);
        if (!handle) throw std::runtime_error("cannot create the Embree device");
        rtcSetDeviceErrorFunction(handle, &Device::onError, this);
        rtcSetDeviceMemoryMonitorFunction(handle, &Device::onMemory, this);
    }
    ~Device() { rtcReleaseDevice(handle); }

    static void onError(void* user, RTCError code, const char* message) {
        auto* self = static_cast<Device*>(user);
        std::lock_guard lock(self->errorMutex);
        self->lastError = "Embree error " + std::to_string(int(code)) + ": " +
                          (message ? message : "(no message)");
    }
    static bool onMemory(void* user, ssize_t bytes, bool /*post*/) {
        static_cast<Device*>(user)->bytes += bytes;
        return true;
    }
    /// Throws glint::Error at `loc` if Embree reported an error since the last call.
    void check(const FileLoc& loc) {
        std::lock_guard lock(errorMutex);
        if (!lastError.empty()) {
            std::string message = std::move(lastError);
            lastError.clear();
            throwError(loc, message);
        }
    }
};

Device& device() {
    // One device for the process: creating one costs milliseconds and spins up threads.
    static Device instance;
    return instance;
}

// ---- Records and per-query state ---------------------------------------------------------------

enum class GeometryKind { Triangles, User, Instance, NativeSphere };

struct GeometryRecord {
    GeometryKind kind = GeometryKind::Triangles;
    const Shape* shape = nullptr;
    const Material* material = nullptr;
    /// Object to render space; identity for meshes whose vertices were baked into render space.
    Transform renderFromObject;
    Transform objectFromRender;
    bool identity = true;
    /// curvatureRadiusScale(renderFromObject).
    float curvatureScale = 1;
    bool solid = false;     // an analytic solid: spawned origins are settled with its inside()
    bool filtered = false;  // has an occlusion filter for transmissive surfaces
    // Triangles: Embree's own buffers, in the space of renderFromObject.
    const Vec3f* positions = nullptr;  // stride 3 floats (RTC_FORMAT_FLOAT3)
    const uint32_t* indices = nullptr;
    const Vec3f* normals = nullptr;
    const Vec2f* uvs = nullptr;
    // Native spheres: centre and radius in render space.
    Vec3f sphereCenter;
    float sphereRadius = 0;
};

// Per-query state. It begins with Embree's context so that callbacks, which receive a pointer
// to the context, can reach Glint's data (the Embree tutorials' pattern).
struct QueryContext {
    RTCIntersectContext rtc;
    /// Records by top-level geometry ID, for callbacks inside instances to find their instance.
    const std::vector<std::unique_ptr<GeometryRecord>>* records = nullptr;
    SurfaceHit userHit;
    Colour transmittance{1, 1, 1};
    /// The latest triangle crossings counted by the transmission filter: a ray through an edge
    /// or vertex shared by several triangles is reported by each, and must be attenuated once.
    /// Those reports come together (one leaf), so a short ring of recent crossings suffices.
    struct Crossing {
        unsigned geomID, instID, primID;
        float t;
    };
    static constexpr int kRecentCrossings = 16;
    Crossing crossings[kRecentCrossings];
    int crossingCount = 0;
};
static_assert(offsetof(QueryContext, rtc) == 0);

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

Ray toObject(const GeometryRecord& rec, const Ray& ray) {
    if (rec.identity) return ray;
    // The direction is not renormalised, so t means the same in both spaces.
    return {rec.objectFromRender.point(ray.o), rec.objectFromRender.vector(ray.d)};
}

// Embree intersects a triangle with the plane of its float normal e2 x e1 (Moeller-Trumbore),
// whose cross product cancels for long thin triangles: the plane it tests may be tilted against
// the true one by the normal's error across it, and so lie off the triangle by that tilt times
// the triangle's extent. A spawned ray offset by less would hit the triangle it leaves (shadow
// acne on a finely segmented cylinder's 1900:1 sides). Each edge is one rounded subtraction and
// each normal component a difference of two rounded products, so component i is off by at most
// gamma(4) times its products' magnitudes; only the part of that error across the normal tilts
// the plane. Grows the hit point's bound by the resulting distance. (putWidestAngleFirst keeps
// this small except for needles, whose every pair of edges cancels.)
Vec3f addEmbreePlaneError(const Vec3f& pError, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2) {
    Vec3d v0(p0), v1(p1), v2(p2);
    Vec3d a = abs(v0 - v1), b = abs(v2 - v0), c = abs(v2 - v1);
    Vec3d normal = cross(v0 - v1, v2 - v0);
    double normalLength = length(normal);
    if (!(normalLength > 0)) return pError;
    Vec3d n = normal / normalLength;
    Vec3d products{a.y * b.z + a.z * b.y, a.z * b.x + a.x * b.z, a.x * b.y + a.y * b.x};
    double across = 0;
    for (int i = 0; i < 3; ++i) across += products[i] * std::sqrt(std::max(0.0, 1 - n[i] * n[i]));
    double extent = std::max({length(a), length(b), length(c)});
    float tilt = nextFloatUp(float(double(gamma(4)) * across / normalLength * extent));
    return {nextFloatUp(pError.x + tilt), nextFloatUp(pError.y + tilt),
            nextFloatUp(pError.z + tilt)};
}

// Embree's triangle test uses the normal (v2 - v0) x (v0 - v1) of the edges at v0. At a sliver's
// narrow corner those edges are nearly parallel and the product cancels (a quad of a finely
// segmented cylinder split into two 1900:1 triangles: one of them would get a plane tilted by
// 1e-4, and it sticks out above its neighbour). Rotating each triangle's corners, which keeps its
// winding, so that v0 is its widest angle makes the product well conditioned for every triangle
// with an angle near 90 degrees, which is what split quads have.
void putWidestAngleFirst(const Vec3f* positions, uint32_t* indices, size_t triangles) {
    for (size_t t = 0; t < triangles; ++t) {
        uint32_t* tri = indices + 3 * t;
        int widest = 0;
        double lowestCosine = 2;
        for (int k = 0; k < 3; ++k) {
            Vec3d a(positions[tri[k]]), b(positions[tri[(k + 1) % 3]]),
                c(positions[tri[(k + 2) % 3]]);
            Vec3d u = b - a, v = c - a;
            double uu = dot(u, u), vv = dot(v, v);
            if (!(uu > 0 && vv > 0)) break;  // degenerate: leave it as it is
            double cosine = dot(u, v) / std::sqrt(uu * vv);
            if (cosine < lowestCosine) lowestCosine = cosine, widest = k;
        }
        std::rotate(tri, tri + widest, tri + 3);
    }
}

// Grows an error box by the sag of a surface of curvature radius `radius` across it (see
// ShapeHit::curvatureRadius). The sag never exceeds the box's diagonal: every surface point in the
// box is that close to the tangent plane.
Vec3f addCurvatureSag(const Vec3f& pError, float radius) {
    if (!(radius < kInfinity)) return pError;
    double e2 = dot(Vec3d(pError), Vec3d(pError));
    double sag =
        radius > 0 ? std::min(e2 / (2 * double(radius)), 2 * std::sqrt(e2)) : 2 * std::sqrt(e2);
    float g = nextFloatUp(float(sag));
    return {nextFloatUp(pError.x + g), nextFloatUp(pError.y + g), nextFloatUp(pError.z + g)};
}

// SurfaceHit::settleOrigin for analytic solids. The origin offset along ng is right on a smooth
// patch, but where the error box reaches over an edge onto another face it can lie outside that
// face. Steps of a few error-box diagonals along the ray, doubling, are taken until the exact
// inside() agrees with the side the ray goes to: the origin stays on the ray, within the error
// scale of the hit and within `reach`. Gives up (keeping the offset origin) after 2^8 boxes.
Vec3f settleOnSolid(const SurfaceHit& hit, const Vec3f& origin, const Vec3f& d, float reach) {
    const auto& rec = *static_cast<const GeometryRecord*>(hit.solid);
    bool wantInside = dot(d, hit.ng) < 0;
    auto inside = [&](const Vec3f& o) {
        return rec.shape->inside(rec.identity ? Vec3d(o) : rec.objectFromRender.point(Vec3d(o)));
    };
    if (inside(origin) == wantInside) return origin;
    Vec3d dir = normalize(Vec3d(d));
    double step = length(Vec3d(hit.pError));
    if (!(step > 0))
        step = double(nextFloatUp(maxComponent(abs(origin)))) - double(maxComponent(abs(origin)));
    for (int k = 0; k <= 8 && step < double(reach); ++k, step *= 2) {
        Vec3f o(Vec3d(origin) + dir * step);
        if (inside(o) != wantInside) continue;
        // The first point on the right side may lie within rounding of the boundary: one more
        // step, when it is still on that side and within reach, leaves a margin.
        if (2 * step >= double(reach)) return o;
        Vec3f further(Vec3d(origin) + dir * (2 * step));
        return inside(further) == wantInside ? further : o;
    }
    return origin;
}

SurfaceHit toRender(const GeometryRecord& rec, const ShapeHit& sh) {
    SurfaceHit h;
    h.t = sh.t;
    h.uv = sh.uv;
    h.material = rec.material;
    if (rec.identity) {
        h.p = sh.p;
        h.pError = sh.pError;
        h.ng = sh.ng;
        h.ns = sh.ns;
    } else {
        h.p = rec.renderFromObject.point(sh.p, sh.pError, &h.pError);
        h.ng = normalize(rec.renderFromObject.normal(sh.ng));
        h.ns = normalize(rec.renderFromObject.normal(sh.ns));
    }
    h.pError = addCurvatureSag(h.pError, sh.curvatureRadius * rec.curvatureScale);
    if (rec.solid) {
        h.settleOrigin = &settleOnSolid;
        h.solid = &rec;
    }
    return h;
}

// ---- User-geometry adapter: analytic shapes never see Embree ------------------------------------

void userBounds(const RTCBoundsFunctionArguments* args) {
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    Bounds3f b = rec.shape->bounds(args->primID);
    if (!rec.identity) b = rec.renderFromObject.bounds(b);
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

// Glint only issues single rays (rtcIntersect1/rtcOccluded1), so N is always 1 here.
void userIntersect(const RTCIntersectFunctionNArguments* args) {
    if (args->N != 1 || !args->valid[0]) return;
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
    Ray ray{{rh->ray.org_x, rh->ray.org_y, rh->ray.org_z},
            {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z}};
    ShapeHit sh;
    if (!rec.shape->intersect(args->primID, toObject(rec, ray), rh->ray.tnear, rh->ray.tfar, &sh))
        return;
    SurfaceHit h = toRender(rec, sh);
    RTCHit potential;
    fillHit(potential, h, args->primID, args->geomID, args->context);
    float oldTfar = rh->ray.tfar;
    rh->ray.tfar = sh.t;
    int valid = -1;
    RTCFilterFunctionNArguments fargs{&valid,
                                      args->geometryUserPtr,
                                      args->context,
                                      reinterpret_cast<RTCRayN*>(&rh->ray),
                                      reinterpret_cast<RTCHitN*>(&potential),
                                      1};
    rtcFilterIntersection(args, &fargs);
    if (valid == -1) {
        rh->hit = potential;
        reinterpret_cast<QueryContext*>(args->context)->userHit = h;
    } else {
        rh->ray.tfar = oldTfar;
    }
}

void userOccluded(const RTCOccludedFunctionNArguments* args) {
    if (args->N != 1 || !args->valid[0]) return;
    const auto& rec = *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    auto* r = reinterpret_cast<RTCRay*>(args->ray);
    Ray objRay = toObject(rec, {{r->org_x, r->org_y, r->org_z}, {r->dir_x, r->dir_y, r->dir_z}});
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
        SurfaceHit h = toRender(rec, sh);
        RTCHit potential;
        fillHit(potential, h, args->primID, args->geomID, args->context);
        float oldTfar = r->tfar;
        r->tfar = sh.t;
        int valid = -1;
        RTCFilterFunctionNArguments fargs{&valid,
                                          args->geometryUserPtr,
                                          args->context,
                                          reinterpret_cast<RTCRayN*>(r),
                                          reinterpret_cast<RTCHitN*>(&potential),
                                          1};
        rtcFilterOcclusion(args, &fargs);
        if (valid == -1) {
            r->tfar = -kInfinity;
            return;
        }
        r->tfar = oldTfar;
        tMin = sh.t;
    }
}

// True when this triangle crossing was already counted: the same mesh, a triangle sharing a
// vertex with one counted before, and a t equal up to the triangle test's rounding (gamma(7) t,
// as for hit points). Distinct surfaces (two sides of a thin pane, touching objects) share no
// vertex and are each counted. Records the crossing otherwise.
bool isRepeatedCrossing(QueryContext& ctx, const GeometryRecord& rec, unsigned geomID,
                        unsigned instID, unsigned primID, float t) {
    const uint32_t* tri = rec.indices + 3 * size_t(primID);
    int stored = std::min(ctx.crossingCount, QueryContext::kRecentCrossings);
    for (int i = 0; i < stored; ++i) {
        const QueryContext::Crossing& c = ctx.crossings[i];
        if (c.geomID != geomID || c.instID != instID ||
            std::abs(c.t - t) > gamma(7) * std::max(c.t, t))
            continue;
        const uint32_t* other = rec.indices + 3 * size_t(c.primID);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                if (tri[a] == other[b]) return true;
    }
    ctx.crossings[ctx.crossingCount++ % QueryContext::kRecentCrossings] = {geomID, instID, primID,
                                                                           t};
    return false;
}

// Occlusion filter of transmissive geometry: multiplies the surface's transmission into the
// query's transmittance and lets the ray go on unless nothing is left.
void transmissionFilter(const RTCFilterFunctionNArguments* args) {
    if (args->N != 1 || args->valid[0] == 0) return;
    auto* ctx = reinterpret_cast<QueryContext*>(args->context);
    // A mesh shared by several placements has one geometry; the material is the placement's.
    unsigned instance = RTCHitN_instID(args->hit, 1, 0, 0);
    const auto& rec = instance != RTC_INVALID_GEOMETRY_ID
                          ? *(*ctx->records)[instance]
                          : *static_cast<const GeometryRecord*>(args->geometryUserPtr);
    if (!rec.material->mayTransmit()) return;  // an opaque placement of a shared mesh: blocked
    if (rec.indices &&
        isRepeatedCrossing(*ctx, rec, RTCHitN_geomID(args->hit, 1, 0), instance,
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

// Embree's builders square box extents (surface areas), so boxes beyond sqrt(FLT_MAX) overflow
// and the shape silently drops out of the BVH; NaN bounds do the same. Refuse both.
const float kMaxRenderExtent = 0.5f * std::sqrt(std::numeric_limits<float>::max());

void checkBounds(const Bounds3f& b, const ShapeRecord& s) {
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(b.lower[i]) <= kMaxRenderExtent &&
              std::abs(b.upper[i]) <= kMaxRenderExtent)) {
            char limit[32];
            std::snprintf(limit, sizeof limit, "%.3g", double(kMaxRenderExtent));
            throwError(s.loc, "shape '" + s.typeName +
                                  "' does not fit in render space: its bounds "
                                  "reach beyond " +
                                  limit + " (Embree works in single precision)");
        }
}

void checkBounds(const Shape& shape, const ShapeRecord& s) {
    for (uint32_t prim = 0; prim < shape.primitiveCount(); ++prim)
        for (const Transform& t : s.renderFromObject) checkBounds(t.bounds(shape.bounds(prim)), s);
}

void checkBounds(const TriangleMesh& mesh, const ShapeRecord& s) {
    Bounds3f objectBounds;
    for (const Vec3f& p : mesh.positions) objectBounds.extend(p);
    for (const Transform& t : s.renderFromObject) checkBounds(t.bounds(objectBounds), s);
}

// A plugin's mesh is data from outside: an index or array size that does not match would be
// an out-of-bounds read deep inside a render.
void checkMesh(const TriangleMesh& mesh, const ShapeRecord& s) {
    auto fail = [&](const std::string& what) {
        throwError(s.loc, "shape '" + s.typeName + "' gave an invalid mesh: " + what);
    };
    if (mesh.indices.size() % 3 != 0) fail("the index count is not a multiple of 3");
    for (uint32_t i : mesh.indices)
        if (i >= mesh.positions.size())
            fail("index " + std::to_string(i) + " exceeds the " +
                 std::to_string(mesh.positions.size()) + " vertices");
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.positions.size())
        fail("it has " + std::to_string(mesh.normals.size()) + " normals for " +
             std::to_string(mesh.positions.size()) + " vertices");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size())
        fail("it has " + std::to_string(mesh.uvs.size()) + " uvs for " +
             std::to_string(mesh.positions.size()) + " vertices");
    for (const Vec3f& p : mesh.positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            fail("a vertex position is not finite");
    checkBounds(mesh, s);
}

// A sphere Embree intersected natively: Embree gives t and an unnormalised normal; the point is
// rebuilt from o + t d and reprojected onto the sphere in double, as the analytic sphere does,
// so both contenders report equally accurate hits.
void resolveNativeSphere(const GeometryRecord& rec, const Ray& ray, float t, SurfaceHit* hit) {
    Vec3d c(rec.sphereCenter);
    Vec3d local = Vec3d(ray.o) + Vec3d(ray.d) * double(t) - c;
    double len = length(local);
    local =
        len > 0 ? local * (double(rec.sphereRadius) / len) : Vec3d{0, double(rec.sphereRadius), 0};
    hit->p = Vec3f(local + c);
    // As the analytic sphere: a few double roundings of |local| + |c|, then one float rounding.
    Vec3f e = abs(hit->p) * gamma(1) + Vec3f((abs(local) + abs(c)) * gammaD(8));
    hit->pError =
        addCurvatureSag({nextFloatUp(e.x), nextFloatUp(e.y), nextFloatUp(e.z)}, rec.sphereRadius);
    Vec3f n(local / double(rec.sphereRadius));
    hit->ng = hit->ns = n;
    double phi = std::atan2(double(n.z), double(n.x));
    if (phi < 0) phi += 2 * 3.14159265358979323846;
    hit->uv = {float(phi / (2 * 3.14159265358979323846)),
               float(std::acos(std::clamp(double(n.y), -1.0, 1.0)) / 3.14159265358979323846)};
    hit->material = rec.material;
}

// Embree's native spheres are round in render space: their transform may rotate, translate and
// scale uniformly, but not stretch or shear.
bool uniformScale(const Transform& t, double* scale) {
    Vec3d c[3];
    for (int i = 0; i < 3; ++i) c[i] = {t.matrix().m[0][i], t.matrix().m[1][i], t.matrix().m[2][i]};
    double s0 = length(c[0]);
    // The columns of a similarity are orthogonal and of equal length. Embree keeps the radius
    // as a float: a stretch below a few float ulps of it cannot show, anything above would.
    double tol = 4 * double(std::numeric_limits<float>::epsilon()) * s0;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(length(c[i]) - s0) > tol) return false;
        if (std::abs(dot(c[i], c[(i + 1) % 3])) > tol * s0) return false;
    }
    *scale = s0;
    return true;
}

}  // namespace

// ---- Scene ------------------------------------------------------------------------------------

struct EmbreeScene::Impl {
    RTCScene scene = nullptr;
    std::vector<RTCScene> childScenes;
    // Indexed by the geometry ID in the top-level scene.
    std::vector<std::unique_ptr<GeometryRecord>> records;
    // Records of meshes inside instanced child scenes (not indexed by top-level IDs).
    std::vector<std::unique_ptr<GeometryRecord>> meshRecords;
    // Shapes without finite bounds (infinite planes), outside the BVH: their IDs follow the
    // Embree geometry IDs in `records`.
    std::vector<unsigned> unbounded;

    ~Impl() {
        for (RTCScene s : childScenes) rtcReleaseScene(s);
        if (scene) rtcReleaseScene(scene);
    }

    // Creates a triangle geometry in `target` with vertices mapped by `bake` (identity when
    // the mesh will be instanced). Returns the geometry's buffers in `rec`.
    RTCGeometry makeTriangles(const TriangleMesh& mesh, const Transform* bake,
                              GeometryRecord* rec) {
        RTCDevice dev = device().handle;
        RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* pos = static_cast<float*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                    3 * sizeof(float), mesh.positions.size()));
        auto* idx = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(uint32_t), mesh.triangleCount()));
        if (!pos || !idx) return geom;
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            Vec3f p = bake ? bake->point(mesh.positions[i]) : mesh.positions[i];
            pos[3 * i] = p.x, pos[3 * i + 1] = p.y, pos[3 * i + 2] = p.z;
        }
        std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * mesh.triangleCount(), idx);
        // A mirroring transform reverses the winding of baked triangles, and the geometric
        // normal follows the winding: swap two corners to keep it pointing outward.
        if (bake && bake->determinant() < 0)
            for (size_t t = 0; t < mesh.triangleCount(); ++t)
                std::swap(idx[3 * t + 1], idx[3 * t + 2]);
        rec->positions = reinterpret_cast<const Vec3f*>(pos);
        rec->indices = idx;
        putWidestAngleFirst(rec->positions, idx, mesh.triangleCount());
        if (!mesh.normals.empty()) {
            auto* normals = new Vec3f[mesh.normals.size()];
            ownedNormals.emplace_back(normals);
            for (size_t i = 0; i < mesh.normals.size(); ++i)
                normals[i] = bake ? normalize(bake->normal(mesh.normals[i])) : mesh.normals[i];
            rec->normals = normals;
        }
        if (!mesh.uvs.empty()) rec->uvs = mesh.uvs.data();
        return geom;
    }
    std::vector<std::unique_ptr<Vec3f[]>> ownedNormals;

    unsigned attach(RTCScene target, RTCGeometry geom, GeometryRecord* rec) {
        rtcSetGeometryUserData(geom, rec);
        if (rec->filtered) rtcSetGeometryOccludedFilterFunction(geom, &transmissionFilter);
        rtcCommitGeometry(geom);
        unsigned id = rtcAttachGeometry(target, geom);
        rtcReleaseGeometry(geom);
        return id;
    }

    // The closest hit on the unbounded shapes with t < tMax: its record ID, or -1.
    int closestUnbounded(const Ray& ray, float tMax, SurfaceHit* hit) const {
        int best = -1;
        for (unsigned id : unbounded) {
            const GeometryRecord& rec = *records[id];
            Ray objRay = toObject(rec, ray);
            for (uint32_t prim = 0; prim < rec.shape->primitiveCount(); ++prim) {
                ShapeHit sh;
                if (!rec.shape->intersect(prim, objRay, 0.f, tMax, &sh)) continue;
                *hit = toRender(rec, sh);
                hit->geometryId = id;
                hit->primitiveId = prim;
                tMax = sh.t;
                best = int(id);
            }
        }
        return best;
    }

    // What the unbounded shapes let through along the ray up to tMax (black when an opaque one
    // is in the way); every crossing of a transmissive one attenuates.
    Colour unboundedTransmittance(const Ray& ray, float tMax) const {
        Colour through(1.f);
        for (unsigned id : unbounded) {
            const GeometryRecord& rec = *records[id];
            Ray objRay = toObject(rec, ray);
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

    void addRecord(unsigned id, std::unique_ptr<GeometryRecord> rec) {
        if (records.size() <= id) records.resize(id + 1);
        records[id] = std::move(rec);
    }
};

EmbreeScene::EmbreeScene(const SceneDescription& desc, Options options)
    : impl_(std::make_unique<Impl>()),
      background_(desc.background),
      ambientLight_(desc.ambientLight) {
    for (const auto& l : desc.lights) lights_.push_back(l.get());
    auto start = std::chrono::steady_clock::now();
    Device& dev = device();
    int64_t bytesBefore = dev.bytes.load();
    dev.check(FileLoc{desc.file});

    Impl& im = *impl_;
    im.scene = rtcNewScene(dev.handle);
    rtcSetSceneFlags(im.scene, options.robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);

    // A mesh is instanced when it is placed more than once, whether by one shape's "instances"
    // or by several shapes sharing the mesh (the same file): one BVH, one instance a placement.
    std::map<const TriangleMesh*, size_t> placements;
    std::map<const TriangleMesh*, bool> anyTransmissive;
    for (const ShapeRecord& s : desc.shapes) {
        NativeGeometry native = s.shape->nativeGeometry();
        if (native.type != NativeGeometry::Type::Triangles) continue;
        placements[native.mesh] += s.renderFromObject.size();
        anyTransmissive[native.mesh] = anyTransmissive[native.mesh] || s.material->mayTransmit();
    }
    std::map<const TriangleMesh*, std::pair<RTCScene, const GeometryRecord*>> shared;
    std::vector<std::unique_ptr<GeometryRecord>> unbounded;

    for (const ShapeRecord& s : desc.shapes) {
        NativeGeometry native = s.shape->nativeGeometry();
        const TriangleMesh* mesh =
            native.type == NativeGeometry::Type::Triangles ? native.mesh : nullptr;
        if (mesh)
            checkMesh(*mesh, s);
        else if (s.shape->bounded())
            checkBounds(*s.shape, s);
        bool transmissive = s.material && s.material->mayTransmit();
        if (mesh && placements[mesh] > 1) {
            auto [it, first] = shared.try_emplace(mesh);
            if (first) {
                RTCScene child = rtcNewScene(dev.handle);
                im.childScenes.push_back(child);
                auto meshRec = std::make_unique<GeometryRecord>();
                meshRec->shape = s.shape.get();
                meshRec->material = s.material;
                meshRec->filtered = anyTransmissive[mesh];
                RTCGeometry g = im.makeTriangles(*mesh, nullptr, meshRec.get());
                im.attach(child, g, meshRec.get());
                rtcCommitScene(child);
                dev.check(s.loc);
                it->second = {child, meshRec.get()};
                im.meshRecords.push_back(std::move(meshRec));  // the child geometry points at it
            }
            auto [child, meshRec] = it->second;
            for (const Transform& t : s.renderFromObject) {
                auto rec = std::make_unique<GeometryRecord>(*meshRec);
                rec->kind = GeometryKind::Instance;
                rec->shape = s.shape.get();
                rec->material = s.material;
                rec->filtered = transmissive;
                rec->renderFromObject = t;
                rec->objectFromRender = t.inverse();
                rec->identity = false;
                RTCGeometry inst = rtcNewGeometry(dev.handle, RTC_GEOMETRY_TYPE_INSTANCE);
                rtcSetGeometryInstancedScene(inst, child);
                float xfm[12];
                for (int r = 0; r < 3; ++r)
                    for (int c = 0; c < 4; ++c) xfm[r * 4 + c] = float(t.matrix().m[r][c]);
                rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, xfm);
                rtcCommitGeometry(inst);
                unsigned id = rtcAttachGeometry(im.scene, inst);
                rtcReleaseGeometry(inst);
                im.addRecord(id, std::move(rec));
                ++instances_;
            }
            continue;
        }
        for (const Transform& t : s.renderFromObject) {
            auto rec = std::make_unique<GeometryRecord>();
            rec->shape = s.shape.get();
            rec->material = s.material;
            rec->filtered = transmissive;
            RTCGeometry g;
            if (!mesh && !s.shape->bounded()) {
                rec->kind = GeometryKind::User;
                rec->renderFromObject = t;
                rec->objectFromRender = t.inverse();
                rec->identity = t.isIdentity();
                rec->curvatureScale = curvatureRadiusScale(t);
                rec->solid = s.shape->isSolid();
                unbounded.push_back(std::move(rec));
                continue;
            }
            if (native.type == NativeGeometry::Type::SpherePoints) {
                double scale = 1;
                if (!uniformScale(t, &scale))
                    throwError(s.loc, "shape '" + s.typeName +
                                          "': Embree's native spheres need a transform without "
                                          "non-uniform scale or shear");
                rec->kind = GeometryKind::NativeSphere;
                rec->sphereCenter = t.point(native.center);
                rec->sphereRadius = float(native.radius * scale);
                g = rtcNewGeometry(dev.handle, RTC_GEOMETRY_TYPE_SPHERE_POINT);
                auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
                    g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
                if (v) {
                    v[0] = rec->sphereCenter.x, v[1] = rec->sphereCenter.y;
                    v[2] = rec->sphereCenter.z, v[3] = rec->sphereRadius;
                }
            } else if (mesh) {
                rec->kind = GeometryKind::Triangles;
                g = im.makeTriangles(*mesh, t.isIdentity() ? nullptr : &t, rec.get());
            } else {
                rec->kind = GeometryKind::User;
                rec->renderFromObject = t;
                rec->objectFromRender = t.inverse();
                rec->identity = t.isIdentity();
                rec->curvatureScale = curvatureRadiusScale(t);
                rec->solid = s.shape->isSolid();
                g = rtcNewGeometry(dev.handle, RTC_GEOMETRY_TYPE_USER);
                rtcSetGeometryUserPrimitiveCount(g, s.shape->primitiveCount());
                rtcSetGeometryBoundsFunction(g, &userBounds, nullptr);
                rtcSetGeometryIntersectFunction(g, &userIntersect);
                rtcSetGeometryOccludedFunction(g, &userOccluded);
            }
            GeometryRecord* raw = rec.get();
            // Geometry IDs are assigned in attach order; records are looked up by them.
            unsigned id = im.attach(im.scene, g, raw);
            im.addRecord(id, std::move(rec));
            dev.check(s.loc);
        }
    }
    for (auto& rec : unbounded) {
        im.unbounded.push_back(unsigned(im.records.size()));
        im.records.push_back(std::move(rec));
    }
    rtcCommitScene(im.scene);
    dev.check(FileLoc{desc.file});
    sharedMeshes_ = int(shared.size());
    buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    acceleratorBytes_ = dev.bytes.load() - bytesBefore;
}

EmbreeScene::~EmbreeScene() = default;

bool EmbreeScene::intersect(const Ray& ray, float tMax, SurfaceHit* hit) const {
    if (!isValid(ray, tMax)) return false;
    QueryContext ctx;
    rtcInitIntersectContext(&ctx.rtc);
    ctx.records = &impl_->records;
    // Unbounded shapes first: their hit, if any, shortens the ray Embree traverses.
    SurfaceHit unboundedHit;
    int unboundedId = impl_->closestUnbounded(ray, tMax, &unboundedHit);
    if (unboundedId >= 0) tMax = unboundedHit.t;
    RTCRayHit rh;
    initRayHit(rh, ray, tMax);
    rtcIntersect1(impl_->scene, &ctx.rtc, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        if (unboundedId < 0) return false;
        *hit = unboundedHit;
        return true;
    }
    bool instanced = rh.hit.instID[0] != RTC_INVALID_GEOMETRY_ID;
    unsigned id = instanced ? rh.hit.instID[0] : rh.hit.geomID;
    const GeometryRecord& rec = *impl_->records[id];
    if (rec.kind == GeometryKind::User) {
        *hit = ctx.userHit;
    } else if (rec.kind == GeometryKind::NativeSphere) {
        resolveNativeSphere(rec, ray, rh.ray.tfar, hit);
    } else {
        // Triangles: rebuild the hit from the barycentrics rather than o + t d, whose error grows
        // with t; the bound is pbrt-v4's gamma(7) sum |b_i p_i| (section 6.8.5).
        const uint32_t* tri = rec.indices + 3 * size_t(rh.hit.primID);
        const Vec3f &p0 = rec.positions[tri[0]], &p1 = rec.positions[tri[1]],
                    &p2 = rec.positions[tri[2]];
        float b1 = rh.hit.u, b2 = rh.hit.v, b0 = 1 - b1 - b2;
        Vec3f p = p0 * b0 + p1 * b1 + p2 * b2;
        Vec3f pError = (abs(p0 * b0) + abs(p1 * b1) + abs(p2 * b2)) * gamma(7);
        pError = addEmbreePlaneError(pError, p0, p1, p2);
        Vec3f ng = normalize(cross(p1 - p0, p2 - p0));
        Vec3f ns = ng;
        if (rec.normals) {
            Vec3f n =
                rec.normals[tri[0]] * b0 + rec.normals[tri[1]] * b1 + rec.normals[tri[2]] * b2;
            float len = length(n);
            if (len > 0) {
                ns = n / len;
                // Authored normals say which side is outside; the winding may disagree.
                ng = faceForward(ng, ns);
            }
        }
        Vec2f uv{b1, b2};
        if (rec.uvs) {
            const Vec2f &a = rec.uvs[tri[0]], &b = rec.uvs[tri[1]], &c = rec.uvs[tri[2]];
            uv = {a.x * b0 + b.x * b1 + c.x * b2, a.y * b0 + b.y * b1 + c.y * b2};
        }
        hit->t = rh.ray.tfar;
        hit->uv = uv;
        if (instanced) {
            hit->p = rec.renderFromObject.point(p, pError, &hit->pError);
            hit->ng = normalize(rec.renderFromObject.normal(ng));
            hit->ns = normalize(rec.renderFromObject.normal(ns));
        } else {
            hit->p = p;
            hit->pError = pError;
            hit->ng = ng;
            hit->ns = ns;
        }
        hit->material = rec.material;
    }
    hit->t = rh.ray.tfar;
    hit->geometryId = id;
    hit->primitiveId = rh.hit.primID;
    return true;
}

Colour EmbreeScene::transmittance(const Ray& ray, float tMax) const {
    if (!isValid(ray, tMax)) return Colour(0.f);
    Colour through = impl_->unboundedTransmittance(ray, tMax);
    if (through.isBlack()) return through;
    QueryContext ctx;
    rtcInitIntersectContext(&ctx.rtc);
    ctx.records = &impl_->records;
    RTCRay r;
    initRay(r, ray, tMax);
    rtcOccluded1(impl_->scene, &ctx.rtc, &r);
    if (r.tfar == -kInfinity) return Colour(0.f);
    return ctx.transmittance * through;
}

bool EmbreeScene::rawIntersect(const Ray& ray, float tMax) const {
    if (!isValid(ray, tMax)) return false;
    SurfaceHit unboundedHit;
    bool hitUnbounded = impl_->closestUnbounded(ray, tMax, &unboundedHit) >= 0;
    if (hitUnbounded) tMax = unboundedHit.t;
    QueryContext ctx;
    rtcInitIntersectContext(&ctx.rtc);
    ctx.records = &impl_->records;
    RTCRayHit rh;
    initRayHit(rh, ray, tMax);
    rtcIntersect1(impl_->scene, &ctx.rtc, &rh);
    return hitUnbounded || rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
}

bool EmbreeScene::rawOccluded(const Ray& ray, float tMax) const {
    if (!isValid(ray, tMax)) return true;
    SurfaceHit unboundedHit;
    if (impl_->closestUnbounded(ray, tMax, &unboundedHit) >= 0) return true;
    QueryContext ctx;
    rtcInitIntersectContext(&ctx.rtc);
    ctx.records = &impl_->records;
    RTCRay r;
    initRay(r, ray, tMax);
    rtcOccluded1(impl_->scene, &ctx.rtc, &r);
    return r.tfar == -kInfinity;
}

void configureThreadForEmbree() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

}  // namespace glint
