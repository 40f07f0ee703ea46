// SPDX-License-Identifier: Apache-2.0
// Shapes: analytic ones are intersected by the plugin in object space (the host wraps them in
// Embree user geometry); others hand the host a native-geometry description (triangles, sphere
// points), which Embree intersects itself.
#pragma once

#include <glint/counters.h>
#include <glint/error.h>
#include <glint/math.h>
#include <glint/object.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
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
    /// Partial derivatives of p with respect to u and v, in object space: textures filter over
    /// the footprint they span. Zero (the default) when the shape does not give them; its
    /// texture lookups are then unfiltered.
    Vec3f dpdu, dpdv;
    /// Smallest principal radius of curvature of the surface at the hit, in object space
    /// (infinity where it is flat). The host adds the surface's sag across the error box,
    /// |pError|^2 / (2 radius), to the bound in render space: offsetting a spawned ray along the
    /// normal by the box alone clears the tangent plane, but a small surface curves back across
    /// it within the box (a 0.05-radius sphere at 1e4, where an ulp is 1e-3).
    float curvatureRadius = std::numeric_limits<float>::infinity();
};

/// A point an emissive shape chose on its surface for a shaded point (Shape::sampleFrom).
struct ShapeSample {
    /// The point, a bound on its absolute error, and the unit outward (geometric) normal there.
    Vec3f p, pError, n;
    /// Density of the direction from the shaded point to p, per unit solid angle.
    float pdf = 0;
};

/// A mesh vertex's tangent frame as glTF's VEC4 TANGENT gives it: `direction` along dp/du (in
/// the plane of the vertex's normal), `sign` -1 or 1, the bitangent being
/// cross(normal, direction) * sign, which points along dp/dv (up the image: Glint's v grows
/// upwards); -1 where the uv layout is mirrored.
struct VertexTangent {
    Vec3f direction;
    float sign = 1;
};

/// Triangles in object space. Indices are validated by the shape before it returns the mesh.
struct TriangleMesh {
    std::vector<Vec3f> positions;
    std::vector<uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
    std::vector<Vec3f> normals;     // optional, one per vertex
    std::vector<Vec2f> uvs;         // optional, one per vertex
    /// An optional second texture-coordinate set (since ABI 9.0; glTF's TEXCOORD_1), one per
    /// vertex, giving SurfaceHit::uv1.
    std::vector<Vec2f> uvs1;
    /// Optional per-vertex colours and coverage (since ABI 9.0; glTF's COLOR_0), interpolated
    /// into SurfaceHit::vertexColour and vertexAlpha. `alphas` needs `colours`.
    std::vector<Colour> colours;
    std::vector<float> alphas;
    /// Optional per-vertex tangents (since ABI 12.0; glTF's TANGENT, or MikkTSpace's where a
    /// normal map needs them), interpolated into SurfaceHit::tangent and tangentSign. The normal
    /// maps baked against them were baked against this frame, not against each triangle's dp/du.
    std::vector<VertexTangent> tangents;
    uint32_t triangleCount() const { return uint32_t(indices.size() / 3); }
};

/// OpenSubdiv's uniform refinement of a cage to its limit surface, made on demand (since ABI
/// 11.0). The subdiv shape offers it with a cage whose "auto" rates the host sets, so that the
/// host, which knows the camera, can render the cage's triangles instead of Embree's native
/// surface where they meet the pixel error for less memory.
class SubdivisionRefinement {
  public:
    virtual ~SubdivisionRefinement() = default;
    /// The deepest level it refines to (the plugin's limit and the memory budget's), >= 1.
    virtual int maxLevel() const = 0;
    /// The cage refined uniformly to `level` (1 to maxLevel()), every vertex at its limit
    /// position with its limit normal, as a `mesh` gives them: owned by the shape and alive as
    /// long as it is. The host calls it from one thread while it builds the scene.
    virtual const TriangleMesh& uniform(int level) const = 0;
};

/// A Catmull-Clark control cage in object space: faces of any size (Embree takes 3 to 15
/// corners), with OpenSubdiv's and Embree's common feature set. Validated by the shape.
struct SubdivisionCage {
    /// How the surface meets the cage's boundary edges (OpenSubdiv's VtxBoundaryInterpolation).
    enum class Boundary {
        None,      ///< faces on the boundary are not rendered (they only shape their neighbours)
        EdgeOnly,  ///< boundary edges are sharp creases; corners stay smooth
        EdgeAndCorner,  ///< boundary edges sharp, and vertices of one face pinned as corners
    };
    std::vector<Vec3f> positions;
    std::vector<uint32_t> faceSizes;     // corners per face
    std::vector<uint32_t> indices;       // the faces' corners, counter-clockwise seen from outside
    std::vector<uint32_t> creaseEdges;   // vertex pairs of sharpened edges
    std::vector<float> creaseSharpness;  // one per pair; kInfiniteSharpness or more: infinite
    std::vector<uint32_t> cornerVertices;  // sharpened vertices
    std::vector<float> cornerSharpness;    // one per vertex
    std::vector<uint32_t> holes;           // faces left out of the surface
    Boundary boundary = Boundary::EdgeAndCorner;
    /// How face-varying uvs meet their own boundaries (seams) and corners: OpenSubdiv's
    /// face-varying linear interpolation (Sdc::Options::FVarLinearInterpolation), from smooth
    /// everywhere (None) to linear everywhere (All, bilinear on each quad).
    enum class UvInterpolation { None, CornersOnly, CornersPlus1, CornersPlus2, Boundaries, All };
    /// Face-varying texture coordinates (since ABI 9.0): `uvIndices` has one entry per entry of
    /// `indices`, the uv of that face corner in `uvs`, so that faces meeting at a seam can give
    /// a vertex different uvs. Both empty: a hit's uv is its face's own parametrisation.
    std::vector<Vec2f> uvs;
    std::vector<uint32_t> uvIndices;
    UvInterpolation uvInterpolation = UvInterpolation::All;
    /// Embree's tessellation: segments along every edge (one rate, so shared edges agree)...
    float segmentsPerEdge = 8;
    /// ...or, when positive, as many along each edge as make each segment this many pixels of
    /// the image where the edge comes nearest the camera (one rate per edge, so shared edges
    /// agree; the finest of the placements of an instanced cage).
    float pixelsPerSegment = 0;
    /// ...or, when positive (since ABI 10.0), as many along each edge as keep the dicing within
    /// this many pixels of the limit surface by the a-priori model: a cell of side s on a
    /// surface of curvature k lies within k s^2 / 4 of it (the sagitta of its diagonal), so an
    /// edge of length L at pixel width w takes L / sqrt(4 e w / k) segments (at least one).
    float maxPixelError = 0;
    /// With maxPixelError: per entry of `indices`, the limit surface's largest principal
    /// curvature (object space) about the edge from that corner to the next of its face, the
    /// same on both faces of an edge.
    std::vector<float> edgeCurvature;
    /// With maxPixelError (since ABI 11.0), optional: the cage's OpenSubdiv refinement, which
    /// the host renders instead where its cost model finds it cheaper for the pixel error
    /// (the uniform level whose segments are at least each edge's rate). Owned by the shape.
    const SubdivisionRefinement* refinement = nullptr;
    /// OpenSubdiv's convention: a sharpness of 10 or more is infinitely sharp.
    static constexpr float kInfiniteSharpness = 10;
};

/// Geometry a shape hands the host for Embree to intersect natively, in object space. `type`
/// says which of the fields below describe it; the others keep their defaults. A shape whose
/// type is not None is placed and intersected by Embree itself: its analytic intersect() and
/// occluded() are never called, and it cannot be nested in CSG.
///
/// One case per kind of Embree geometry: a new kind takes a Type, a pointer to its data here, and
/// in the Embree layer one builder and one hit resolver.
struct NativeGeometry {
    enum class Type {
        None,          ///< analytic: the host calls the shape's intersect() (Embree user geometry)
        Triangles,     ///< `mesh` (RTC_GEOMETRY_TYPE_TRIANGLE)
        SpherePoints,  ///< a sphere of `radius` about `center` (RTC_GEOMETRY_TYPE_SPHERE_POINT)
        Subdivision,   ///< `subdiv` (RTC_GEOMETRY_TYPE_SUBDIVISION), since ABI 6.0
    };
    Type type = Type::None;
    /// Triangles. Owned by the shape and alive as long as it is; shapes that return the same
    /// mesh share one Embree BVH, placed once per shape and transform (Embree instancing).
    const TriangleMesh* mesh = nullptr;
    /// SpherePoints.
    Vec3f center;
    float radius = 0;
    /// Subdivision. Owned by the shape and alive as long as it is; shared and placed as meshes
    /// are.
    const SubdivisionCage* cage = nullptr;

    static NativeGeometry triangles(const TriangleMesh* mesh) {
        return {Type::Triangles, mesh, {}, 0, nullptr};
    }
    static NativeGeometry spherePoint(const Vec3f& center, float radius) {
        return {Type::SpherePoints, nullptr, center, radius, nullptr};
    }
    static NativeGeometry subdivision(const SubdivisionCage* cage) {
        return {Type::Subdivision, nullptr, {}, 0, cage};
    }
};

class GLINT_API Shape : public Object {
  public:
    /// What Embree intersects natively for this shape; Type::None (the default) for analytic
    /// shapes, which implement the interface below.
    virtual NativeGeometry nativeGeometry() const { return {}; }

    /// Number of independently bounded primitives (a sphere has one, a patch mesh one per patch).
    virtual uint32_t primitiveCount() const { return 1; }
    /// Object-space bounds of one primitive; they must contain every hit point and its error box.
    virtual Bounds3f bounds(uint32_t prim) const;
    /// Closest hit with t in (tMin, tMax). The ray is in object space.
    virtual bool intersect(uint32_t prim, const Ray& ray, float tMin, float tMax,
                           ShapeHit* hit) const;
    /// Any hit with t in (tMin, tMax); defaults to intersect().
    virtual bool occluded(uint32_t prim, const Ray& ray, float tMin, float tMax) const;

    /// False for shapes without finite bounds (the infinite plane). A box reaching to infinity
    /// would be the root of every BVH subtree it shares, so the Embree layer keeps such shapes
    /// out of the BVH and tests them on every ray instead, as POV-Ray keeps its infinite objects
    /// out of its bounding hierarchy. bounds() is not called for them.
    virtual bool bounded() const { return true; }

    /// True when the shape is the half-space dot(normal, p) < offset of its object space (a
    /// plane), written to the arguments. CSG bounds an intersection of half-spaces (POV-Ray's
    /// polyhedra) by the polytope they enclose, where each alone is unbounded. Since ABI 11.0.
    virtual bool halfSpace(Vec3d* /*normal*/, double* /*offset*/) const { return false; }

    /// True for closed solids (and half-spaces), which CSG can combine: their intersect()
    /// reports every boundary crossing with `ng` pointing out of the solid, and inside() is
    /// implemented.
    virtual bool isSolid() const { return false; }
    /// Exact point classification of a solid: true when `p` is in its interior, decided on the
    /// implicit function evaluated in double precision (points on the boundary are outside).
    /// Double, so that a point mapped through a transform is classified before any rounding.
    virtual bool inside(const Vec3d& p) const;

    /// Area-light sampling, for shapes that can do it exactly (a sphere by the cone of
    /// directions it subtends, a disk by area). Placed with an emissive material and a transform
    /// that keeps angles (rotation, uniform scale, translation: solid angles are the same in
    /// object and render space), such a one-primitive shape becomes a light that next-event
    /// estimation samples; other emissive shapes are found by BSDF sampling alone.
    /// All in object space: a point on the surface chosen for `ref`, u in [0, 1)^2; false when
    /// none (the default: the shape cannot be sampled).
    virtual bool sampleFrom(const Vec3f& /*ref*/, Vec2f /*u*/, ShapeSample* /*sample*/) const {
        return false;
    }
    /// The density per unit solid angle with which sampleFrom(ref) picks `onSurface`, a point
    /// of the surface with normal `n` that a ray from ref reached first.
    virtual float pdfFrom(const Vec3f& /*ref*/, const Vec3f& /*onSurface*/,
                          const Vec3f& /*n*/) const {
        return 0;
    }
    /// Surface area in object space, for light selection by power; 0 when not sampleable.
    virtual float area() const { return 0; }

    /// Adds the work counters the shape kept while rendering (a root finder's evaluations per
    /// query, kept in ThreadCounters) into `sink`; the host calls it once the render is over,
    /// for `glint render --stats`. A shape holding others (CSG) passes the call on to them.
    /// Since ABI 8.0; the default reports nothing.
    virtual void reportCounters(CounterSink& /*sink*/) const {}
};

/// Which intersector an analytic shape uses. Every analytic shape takes a "method" parameter:
/// "robust" (the default: stable solves and error-bounded hit points) or "naive" (the textbook
/// formulas in single precision, kept so that the stability suite and the charts can show what
/// the robust method buys).
enum class IntersectMethod { Robust, Naive };

/// A shape nested in another (a CSG operand): the shape and its placement in the parent's
/// object space. Built by the host from a nested shape object {"type": ..., "transform": ...}.
struct ChildShape {
    std::shared_ptr<Shape> shape;
    Transform parentFromChild;
    Transform childFromParent;
    bool identity = true;
    std::string typeName;
    FileLoc loc;
};

}  // namespace glint
