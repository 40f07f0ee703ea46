// SPDX-License-Identifier: Apache-2.0
// What an Embree geometry ID stands for: the shape, its material and placement, and the data
// its hit resolver reads. Its own header because the scene build writes records, and the
// user-geometry callbacks, the transmission filter and the queries all read them.
#pragma once

#include <glint/math.h>
#include <glint/placement.h>
#include <glint/shape.h>

#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace glint {

class Light;
class Material;

namespace accel {

struct GeometryRecord {
    /// How Embree intersects the geometry, and so which hit resolver reads the fields below:
    /// Type::None is user geometry, intersected by the shape itself.
    NativeGeometry::Type type = NativeGeometry::Type::None;
    /// An Embree instance of a shared child scene; its fields are a copy of the child's
    /// geometry record with this placement's shape, material and transform.
    bool instance = false;
    const Shape* shape = nullptr;
    const Material* material = nullptr;
    /// The area light of an emissive placement (SurfaceHit::light), or null.
    const Light* light = nullptr;
    /// Object to render space (parentFromChild) and the ray and hit mappings through it, the
    /// ones CSG uses for its operands; identity for meshes whose vertices were baked into render
    /// space.
    Placement placement;
    bool solid = false;        // an analytic solid: spawned origins are settled with its inside()
    bool filtered = false;     // has an occlusion filter for transmissive surfaces
    bool cutout = false;       // triangles whose material may cut them out (alpha): both filters
    bool castsShadows = true;  // false: the occlusion filter lets every shadow ray through

    // Triangles: Embree's own buffers, in the space of renderFromObject.
    const Vec3f* positions = nullptr;  // stride 3 floats (RTC_FORMAT_FLOAT3)
    const uint32_t* indices = nullptr;
    const Vec3f* normals = nullptr;
    const Vec2f* uvs = nullptr;
    const Vec2f* uvs1 = nullptr;              // optional second set
    const Colour* colours = nullptr;          // optional per-vertex colours
    const float* alphas = nullptr;            // optional per-vertex coverage (only with colours)
    const VertexTangent* tangents = nullptr;  // optional, in the space of renderFromObject

    // Subdivision: the Embree geometry, for rtcInterpolate (its vertices are in the space of
    // renderFromObject, as triangles' are). The scene holds the reference.
    RTCGeometry subdivision = nullptr;
    // Its uvs are vertex attribute 0 (face-varying); without, a hit's uv is the face's (u, v).
    bool subdivisionUvs = false;
    // Per face, whether it is one of the cage's holes: Embree tessellates it with the rest (so
    // that its neighbours are shaped as OpenSubdiv shapes them) and the filters reject its hits.
    // Empty when the cage has none.
    std::vector<bool> holeFaces;

    // SpherePoints: centre and radius in render space.
    Vec3f sphereCenter;
    float sphereRadius = 0;
};

/// The texture coordinates of triangle `prim` at barycentrics (b1, b2): interpolated where the
/// mesh has uvs, the barycentrics themselves otherwise.
inline Vec2f triangleUv(const GeometryRecord& rec, uint32_t prim, float b1, float b2) {
    if (!rec.uvs) return {b1, b2};
    const uint32_t* tri = rec.indices + 3 * size_t(prim);
    const Vec2f &a = rec.uvs[tri[0]], &b = rec.uvs[tri[1]], &c = rec.uvs[tri[2]];
    float b0 = 1 - b1 - b2;
    return {a.x * b0 + b.x * b1 + c.x * b2, a.y * b0 + b.y * b1 + c.y * b2};
}

/// The vertex colour and coverage of triangle `prim` at barycentrics (b1, b2): interpolated
/// where the mesh has them, white and opaque otherwise.
inline void triangleColour(const GeometryRecord& rec, uint32_t prim, float b1, float b2,
                           Colour* colour, float* alpha) {
    *colour = Colour(1);
    *alpha = 1;
    if (!rec.colours) return;
    const uint32_t* tri = rec.indices + 3 * size_t(prim);
    float b0 = 1 - b1 - b2;
    *colour = rec.colours[tri[0]] * b0 + rec.colours[tri[1]] * b1 + rec.colours[tri[2]] * b2;
    if (rec.alphas)
        *alpha = rec.alphas[tri[0]] * b0 + rec.alphas[tri[1]] * b1 + rec.alphas[tri[2]] * b2;
}

/// Records by top-level geometry ID (those of the shapes outside the BVH follow Embree's).
using RecordTable = std::vector<std::unique_ptr<GeometryRecord>>;

}  // namespace accel
}  // namespace glint
