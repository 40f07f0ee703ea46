// SPDX-License-Identifier: Apache-2.0
// Shapes: analytic ones are intersected by the plugin in object space (the host wraps them in
// Embree user geometry); mesh shapes hand the host triangles, which Embree intersects natively.
#pragma once

#include <glint/math.h>
#include <glint/object.h>

#include <cstdint>
#include <vector>

namespace glint {

/// An intersection in the shape's object space.
struct ShapeHit {
    float t = 0;
    /// Hit point and a conservative per-axis bound on its absolute error.
    Vec3f p, pError;
    /// Unit geometric normal; it points outward for closed solids.
    Vec3f ng;
    /// Unit shading normal (interpolated or analytic), on the same side as `ng`.
    Vec3f ns;
    Vec2f uv;
};

/// Triangles in object space. Indices are validated by the shape before it returns the mesh.
struct TriangleMesh {
    std::vector<Vec3f> positions;
    std::vector<uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
    std::vector<Vec3f> normals;     // optional, one per vertex
    std::vector<Vec2f> uvs;         // optional, one per vertex
    uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
};

class Shape : public Object {
  public:
    /// Non-null for shapes Embree intersects natively as triangles; the analytic interface below
    /// is then never called.
    virtual const TriangleMesh* triangleMesh() const { return nullptr; }

    /// Number of independently bounded primitives (a sphere has one, a patch mesh one per patch).
    virtual uint32_t primitiveCount() const { return 1; }
    /// Object-space bounds of one primitive; they must contain every hit point and its error box.
    virtual Bounds3f bounds(uint32_t prim) const;
    /// Closest hit with t in (tMin, tMax). The ray is in object space.
    virtual bool intersect(uint32_t prim, const Ray& ray, float tMin, float tMax,
                           ShapeHit* hit) const;
    /// Any hit with t in (tMin, tMax); defaults to intersect().
    virtual bool occluded(uint32_t prim, const Ray& ray, float tMin, float tMax) const;
};

}  // namespace glint
