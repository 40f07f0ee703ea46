// SPDX-License-Identifier: Apache-2.0
#include "accel/scene_build.h"

#include "accel/device.h"
#include "accel/hit_error.h"
#include "accel/subdivision_choice.h"
#include "accel/subdivision_modes.h"
#include "accel/tessellation_rate.h"
#include "accel/transmission_filter.h"
#include "accel/user_geometry.h"

#include <glint/material.h>
#include <glint/shape.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>
#include <utility>

namespace glint::accel {

namespace {

using Type = NativeGeometry::Type;

// What messages about a shape name: where it was written and its type.
struct ShapeOrigin {
    const FileLoc& loc;
    const std::string& typeName;
};

// Embree's builders square box extents (surface areas), so boxes beyond sqrt(FLT_MAX) overflow
// and the shape silently drops out of the BVH; NaN bounds do the same. Refuse both.
const float kMaxRenderExtent = 0.5f * std::sqrt(std::numeric_limits<float>::max());

void checkBounds(const Bounds3f& b, const ShapeOrigin& s) {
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

void checkBounds(const Shape& shape, std::span<const Transform> placements, const ShapeOrigin& s) {
    for (uint32_t prim = 0; prim < shape.primitiveCount(); ++prim)
        for (const Transform& t : placements) checkBounds(t.bounds(shape.bounds(prim)), s);
}

// A plugin's mesh is data from outside: an index or array size that does not match would be
// an out-of-bounds read deep inside a render.
void checkMesh(const TriangleMesh* mesh, std::span<const Transform> placements,
               const ShapeOrigin& s) {
    auto fail = [&](const std::string& what) {
        throwError(s.loc, "shape '" + s.typeName + "' gave an invalid mesh: " + what);
    };
    if (!mesh) fail("the mesh pointer is null");
    if (mesh->indices.size() % 3 != 0) fail("the index count is not a multiple of 3");
    for (uint32_t i : mesh->indices)
        if (i >= mesh->positions.size())
            fail("index " + std::to_string(i) + " exceeds the " +
                 std::to_string(mesh->positions.size()) + " vertices");
    // An optional attribute is empty or has one value per element of what it belongs to.
    auto optionalPer = [&](size_t count, const char* what, size_t of, const char* ofWhat) {
        if (count != 0 && count != of)
            fail("it has " + std::to_string(count) + " " + what + " for " + std::to_string(of) +
                 " " + ofWhat);
    };
    const size_t vertices = mesh->positions.size();
    optionalPer(mesh->normals.size(), "normals", vertices, "vertices");
    optionalPer(mesh->uvs.size(), "uvs", vertices, "vertices");
    optionalPer(mesh->uvs1.size(), "second-set uvs", vertices, "vertices");
    optionalPer(mesh->colours.size(), "colours", vertices, "vertices");
    optionalPer(mesh->alphas.size(), "alphas", mesh->colours.size(), "colours");
    optionalPer(mesh->tangents.size(), "tangents", vertices, "vertices");
    for (const VertexTangent& t : mesh->tangents)
        if (!std::isfinite(t.direction.x + t.direction.y + t.direction.z) ||
            (t.sign != 1 && t.sign != -1))
            fail("a tangent is not finite or its sign is not -1 or 1");
    for (const Vec3f& p : mesh->positions)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            fail("a vertex position is not finite");
    Bounds3f objectBounds;
    for (const Vec3f& p : mesh->positions) objectBounds.extend(p);
    for (const Transform& t : placements) checkBounds(t.bounds(objectBounds), s);
}

// As for meshes: the cage is data from outside, and Embree reads its buffers unchecked.
void checkCage(const SubdivisionCage* cage, std::span<const Transform> placements,
               const ShapeOrigin& s) {
    auto fail = [&](const std::string& what) {
        throwError(s.loc, "shape '" + s.typeName + "' gave an invalid subdivision cage: " + what);
    };
    if (!cage) fail("the cage pointer is null");
    size_t corners = 0;
    for (uint32_t n : cage->faceSizes) {
        if (n < 3 || n > 15) fail("a face has " + std::to_string(n) + " corners (Embree: 3 to 15)");
        corners += n;
    }
    if (cage->faceSizes.empty() || corners != cage->indices.size())
        fail("the face sizes do not add up to the index count");
    size_t nv = cage->positions.size();
    for (uint32_t i : cage->indices)
        if (i >= nv)
            fail("index " + std::to_string(i) + " exceeds the " + std::to_string(nv) + " vertices");
    if (cage->creaseEdges.size() != 2 * cage->creaseSharpness.size())
        fail("the creases and their sharpness differ in number");
    if (cage->cornerVertices.size() != cage->cornerSharpness.size())
        fail("the corners and their sharpness differ in number");
    for (uint32_t i : cage->creaseEdges)
        if (i >= nv) fail("a crease names vertex " + std::to_string(i));
    for (uint32_t i : cage->cornerVertices)
        if (i >= nv) fail("a corner names vertex " + std::to_string(i));
    for (uint32_t f : cage->holes)
        if (f >= cage->faceSizes.size()) fail("a hole names face " + std::to_string(f));
    if (!cage->uvs.empty() || !cage->uvIndices.empty()) {
        if (cage->uvIndices.size() != cage->indices.size())
            fail("it has " + std::to_string(cage->uvIndices.size()) + " uv indices for " +
                 std::to_string(cage->indices.size()) + " face corners");
        for (uint32_t i : cage->uvIndices)
            if (i >= cage->uvs.size())
                fail("uv index " + std::to_string(i) + " exceeds the " +
                     std::to_string(cage->uvs.size()) + " uvs");
        for (const Vec2f& uv : cage->uvs)
            if (!std::isfinite(uv.x + uv.y)) fail("a uv is not finite");
        if (!embreeUvMode(cage->uvInterpolation))
            fail(
                "Embree has no face-varying mode for OpenSubdiv's corners_plus1 and "
                "corners_plus2 uv interpolation");
    }
    if (!(cage->segmentsPerEdge >= 1 && cage->segmentsPerEdge <= 4096))
        fail("the tessellation rate is not 1 to 4096 segments per edge");
    if (!(cage->pixelsPerSegment >= 0 && std::isfinite(cage->pixelsPerSegment)))
        fail("the pixels per segment are not a finite number >= 0");
    if (!(cage->maxPixelError >= 0 && std::isfinite(cage->maxPixelError)))
        fail("the largest pixel error is not a finite number >= 0");
    if (cage->maxPixelError > 0) {
        if (cage->edgeCurvature.size() != cage->indices.size())
            fail("the edge curvatures are not one per face corner");
        for (float k : cage->edgeCurvature)
            if (!(k >= 0 && std::isfinite(k))) fail("an edge curvature is not finite and >= 0");
    }
    Bounds3f objectBounds;
    for (const Vec3f& p : cage->positions) {
        if (!std::isfinite(p.x + p.y + p.z)) fail("a vertex position is not finite");
        objectBounds.extend(p);
    }
    // The limit surface lies in the cage's convex hull.
    for (const Transform& t : placements) checkBounds(t.bounds(objectBounds), s);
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

// The record of an analytic shape, whether it is user geometry or outside the BVH.
void setUpAnalytic(GeometryRecord& rec, const Shape& shape, const Transform& renderFromObject) {
    rec.placement = Placement(renderFromObject);
    rec.solid = shape.isSolid();
}

class GeometryBuilder {
  public:
    /// `footprint`: the camera's pixels, which screen-space tessellation rates follow.
    GeometryBuilder(BuiltScene& out, const PixelFootprint& footprint);
    void add(const ShapeRecord& s);
    /// Commits the scene, once every shape was added.
    void finish(const FileLoc& sceneLoc);

  private:
    // Places a shared mesh (or subdivision cage) once per placement, each an Embree instance of
    // the one child scene every shape with this geometry uses, with the placement's material.
    void instanceMesh(const Shape& shape, const NativeGeometry& native,
                      std::span<const ShapePlacement> placements, const ShapeOrigin& origin);
    // Adds `shape` at one placement as a geometry of its own.
    void addPlaced(const Shape& shape, const NativeGeometry& native,
                   const ShapePlacement& placement, const ShapeOrigin& origin);

    // One builder per NativeGeometry type: creates the Embree geometry of the shape placed by
    // `renderFromObject` and fills the record fields its hit resolver reads.
    RTCGeometry build(const Shape& shape, const NativeGeometry& native,
                      const Transform& renderFromObject, const ShapeOrigin& origin,
                      GeometryRecord* rec);
    RTCGeometry buildUserGeometry(const Shape& shape, const Transform& renderFromObject,
                                  GeometryRecord* rec);
    RTCGeometry buildTriangles(const TriangleMesh& mesh, const Transform& renderFromObject,
                               GeometryRecord* rec);
    RTCGeometry buildSubdivision(const SubdivisionCage& cage, const Transform& renderFromObject,
                                 const ShapeOrigin& origin, GeometryRecord* rec);
    // The level of every face edge of `cage` (indices as Embree has them), one per undirected
    // edge: the finest any placement in viewedFrom_ needs on screen.
    static bool setFaceVaryingUvs(RTCGeometry geom, const SubdivisionCage& cage, bool mirrored);
    void setEdgeLevels(RTCGeometry geom, const SubdivisionCage& cage, const uint32_t* indices,
                       const ShapeOrigin& origin);
    void requireFootprint(const ShapeOrigin& origin) const;
    // "auto": OpenSubdiv's triangles in place of the cage where the cost model finds them
    // cheaper at the rates the placements need; the choice is recorded either way.
    NativeGeometry chooseSubdivisionWay(const NativeGeometry& native,
                                        std::span<const Transform> placements,
                                        const ShapeOrigin& origin);
    RTCGeometry buildSpherePoint(const NativeGeometry& sphere, const Transform& renderFromObject,
                                 const ShapeOrigin& origin, GeometryRecord* rec);

    unsigned attach(RTCScene target, RTCGeometry geom, GeometryRecord* rec);
    void addRecord(unsigned id, std::unique_ptr<GeometryRecord> rec);

    BuiltScene& out_;
    Device& dev_;
    RecordTable unboundedRecords_;
    PixelFootprint footprint_;
    // The placements of the geometry being built, which its screen-space rates follow.
    std::vector<Transform> viewedFrom_;
};

GeometryBuilder::GeometryBuilder(BuiltScene& out, const PixelFootprint& footprint)
    : out_(out), dev_(device()), footprint_(footprint) {}

// An asset with more than one placement is an Embree instance per placement of one mesh BVH;
// an asset placed once is baked into render space (triangles) or wrapped as it is.
void GeometryBuilder::add(const ShapeRecord& s) {
    const Shape& shape = *s.shape;
    NativeGeometry native = shape.nativeGeometry();
    ShapeOrigin origin{s.loc, s.typeName};
    std::vector<Transform> transforms;
    for (const ShapePlacement& p : s.placements) transforms.push_back(p.renderFromObject);
    if (native.type == Type::Triangles)
        checkMesh(native.mesh, transforms, origin);
    else if (native.type == Type::Subdivision)
        checkCage(native.cage, transforms, origin);
    else if (shape.bounded())
        checkBounds(shape, transforms, origin);
    if (native.type == Type::Subdivision && native.cage->maxPixelError > 0) {
        native = chooseSubdivisionWay(native, transforms, origin);
        if (native.type == Type::Triangles) checkMesh(native.mesh, transforms, origin);
    }
    bool shareable = native.type == Type::Triangles || native.type == Type::Subdivision;
    if (shareable && s.placements.size() > 1) {
        instanceMesh(shape, native, s.placements, origin);
        return;
    }
    for (const ShapePlacement& p : s.placements) addPlaced(shape, native, p, origin);
}

NativeGeometry GeometryBuilder::chooseSubdivisionWay(const NativeGeometry& native,
                                                     std::span<const Transform> placements,
                                                     const ShapeOrigin& origin) {
    requireFootprint(origin);
    const SubdivisionCage& cage = *native.cage;
    const std::vector<float> levels =
        cageEdgeLevels(cage, cage.indices.data(), placements, footprint_);
    const SubdivisionRefinement* refinement = cage.refinement;
    const SubdivisionCost cost =
        subdivisionCost(cage, levels, refinement ? refinement->maxLevel() : 0);
    if (!refinement || !refinementIsCheaper(cost)) {
        out_.subdivisionChoices.push_back({origin.loc, false, cost});
        return native;
    }
    out_.subdivisionChoices.push_back({origin.loc, true, cost});
    return NativeGeometry::triangles(&refinement->uniform(cost.level));
}

void GeometryBuilder::instanceMesh(const Shape& shape, const NativeGeometry& native,
                                   std::span<const ShapePlacement> placements,
                                   const ShapeOrigin& origin) {
    // Cut-outs look up texture coordinates the way triangles interpolate them.
    bool cutouts = native.type == Type::Triangles;
    bool anyFiltered = false;
    for (const ShapePlacement& p : placements)
        anyFiltered =
            anyFiltered || (p.material && p.material->mayTransmit()) || p.light || !p.castsShadows;
    RTCScene child = rtcNewScene(dev_.handle());
    out_.childScenes.push_back(child);
    viewedFrom_.clear();
    for (const ShapePlacement& p : placements) viewedFrom_.push_back(p.renderFromObject);
    auto ownedMeshRec = std::make_unique<GeometryRecord>();
    GeometryRecord* meshRec = ownedMeshRec.get();
    meshRec->type = native.type;
    meshRec->shape = &shape;
    meshRec->material = placements.front().material;
    meshRec->filtered = anyFiltered;
    for (const ShapePlacement& p : placements)
        meshRec->cutout = meshRec->cutout || (cutouts && p.material && p.material->hasCutouts());
    attach(child, build(shape, native, Transform{}, origin, meshRec), meshRec);
    rtcCommitScene(child);
    dev_.check(origin.loc);
    out_.meshRecords.push_back(std::move(ownedMeshRec));  // the child geometry points at it
    ++out_.sharedMeshes;
    for (const ShapePlacement& p : placements) {
        const Transform& t = p.renderFromObject;
        auto rec = std::make_unique<GeometryRecord>(*meshRec);
        rec->instance = true;
        rec->shape = &shape;
        rec->material = p.material;
        rec->light = p.light;
        rec->castsShadows = p.castsShadows;
        rec->filtered = (p.material && p.material->mayTransmit()) || p.light || !p.castsShadows;
        rec->cutout = cutouts && p.material && p.material->hasCutouts();
        rec->placement = Placement(t);
        RTCGeometry inst = rtcNewGeometry(dev_.handle(), RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(inst, child);
        float xfm[12];
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) xfm[r * 4 + c] = float(t.matrix().m[r][c]);
        rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, xfm);
        rtcCommitGeometry(inst);
        unsigned id = rtcAttachGeometry(out_.scene, inst);
        rtcReleaseGeometry(inst);
        addRecord(id, std::move(rec));
        ++out_.instances;
    }
}

void GeometryBuilder::addPlaced(const Shape& shape, const NativeGeometry& native,
                                const ShapePlacement& placement, const ShapeOrigin& origin) {
    const Material* material = placement.material;
    const Transform& renderFromObject = placement.renderFromObject;
    auto rec = std::make_unique<GeometryRecord>();
    rec->type = native.type;
    rec->shape = &shape;
    rec->material = material;
    rec->light = placement.light;
    rec->castsShadows = placement.castsShadows;
    rec->filtered =
        (material && material->mayTransmit()) || placement.light || !placement.castsShadows;
    rec->cutout = native.type == Type::Triangles && material && material->hasCutouts();
    if (native.type == Type::None && !shape.bounded()) {
        setUpAnalytic(*rec, shape, renderFromObject);
        unboundedRecords_.push_back(std::move(rec));
        return;
    }
    viewedFrom_.assign(1, renderFromObject);
    RTCGeometry g = build(shape, native, renderFromObject, origin, rec.get());
    // Geometry IDs are assigned in attach order; records are looked up by them.
    unsigned id = attach(out_.scene, g, rec.get());
    addRecord(id, std::move(rec));
    dev_.check(origin.loc);
}

RTCGeometry GeometryBuilder::build(const Shape& shape, const NativeGeometry& native,
                                   const Transform& renderFromObject, const ShapeOrigin& origin,
                                   GeometryRecord* rec) {
    switch (native.type) {
        case Type::None:
            return buildUserGeometry(shape, renderFromObject, rec);
        case Type::Triangles:
            return buildTriangles(*native.mesh, renderFromObject, rec);
        case Type::SpherePoints:
            return buildSpherePoint(native, renderFromObject, origin, rec);
        case Type::Subdivision:
            return buildSubdivision(*native.cage, renderFromObject, origin, rec);
    }
    // A plugin built against another SDK may name a type this host does not know.
    throwError(origin.loc, "shape '" + origin.typeName + "' gave an unknown native geometry type " +
                               std::to_string(int(native.type)));
}

RTCGeometry GeometryBuilder::buildUserGeometry(const Shape& shape,
                                               const Transform& renderFromObject,
                                               GeometryRecord* rec) {
    setUpAnalytic(*rec, shape, renderFromObject);
    return newUserGeometry(dev_.handle(), shape.primitiveCount());
}

// The vertices are baked into render space unless the placement is the identity (which it is
// for the mesh of a child scene, placed by its instances).
RTCGeometry GeometryBuilder::buildTriangles(const TriangleMesh& mesh,
                                            const Transform& renderFromObject,
                                            GeometryRecord* rec) {
    const Transform* bake = renderFromObject.isIdentity() ? nullptr : &renderFromObject;
    RTCGeometry geom = rtcNewGeometry(dev_.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* pos = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                            mesh.positions.size()));
    auto* idx = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), mesh.triangleCount()));
    if (!pos || !idx) return geom;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        Vec3f p = bake ? bake->point(mesh.positions[i]) : mesh.positions[i];
        pos[3 * i] = p.x, pos[3 * i + 1] = p.y, pos[3 * i + 2] = p.z;
    }
    std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * mesh.triangleCount(), idx);
    // A mirroring transform reverses the winding of baked triangles, and the geometric normal
    // follows the winding: swap two corners to keep it pointing outward.
    if (bake && bake->determinant() < 0)
        for (size_t t = 0; t < mesh.triangleCount(); ++t) std::swap(idx[3 * t + 1], idx[3 * t + 2]);
    rec->positions = reinterpret_cast<const Vec3f*>(pos);
    rec->indices = idx;
    putWidestAngleFirst(rec->positions, idx, mesh.triangleCount());
    if (!mesh.normals.empty()) {
        auto* normals = new Vec3f[mesh.normals.size()];
        out_.ownedNormals.emplace_back(normals);
        for (size_t i = 0; i < mesh.normals.size(); ++i)
            normals[i] = bake ? normalize(bake->normal(mesh.normals[i])) : mesh.normals[i];
        rec->normals = normals;
    }
    if (!mesh.uvs.empty()) rec->uvs = mesh.uvs.data();
    if (!mesh.uvs1.empty()) rec->uvs1 = mesh.uvs1.data();
    if (!mesh.colours.empty()) rec->colours = mesh.colours.data();
    if (!mesh.alphas.empty()) rec->alphas = mesh.alphas.data();
    if (!mesh.tangents.empty()) {
        if (bake) {
            // A mirror turns the frame's handedness: cross(normal, tangent) then points against
            // the mapped dp/dv, so the sign follows the determinant.
            const float flip = bake->determinant() < 0 ? -1.f : 1.f;
            auto* tangents = new VertexTangent[mesh.tangents.size()];
            out_.ownedTangents.emplace_back(tangents);
            for (size_t i = 0; i < mesh.tangents.size(); ++i)
                tangents[i] = {bake->vector(mesh.tangents[i].direction),
                               mesh.tangents[i].sign * flip};
            rec->tangents = tangents;
        } else {
            rec->tangents = mesh.tangents.data();
        }
    }
    return geom;
}

template <typename T>
T* newBuffer(RTCGeometry geom, RTCBufferType type, RTCFormat format, size_t count) {
    return static_cast<T*>(rtcSetNewGeometryBuffer(geom, type, 0, format, sizeof(T), count));
}

// Baked into render space as triangles are, unless the placement is the identity (a child
// scene's cage). One tessellation rate for the whole cage: every edge gets it on both sides.
RTCGeometry GeometryBuilder::buildSubdivision(const SubdivisionCage& cage,
                                              const Transform& renderFromObject,
                                              const ShapeOrigin& origin, GeometryRecord* rec) {
    const Transform* bake = renderFromObject.isIdentity() ? nullptr : &renderFromObject;
    RTCGeometry geom = rtcNewGeometry(dev_.handle(), RTC_GEOMETRY_TYPE_SUBDIVISION);
    auto* faces =
        newBuffer<uint32_t>(geom, RTC_BUFFER_TYPE_FACE, RTC_FORMAT_UINT, cage.faceSizes.size());
    auto* idx =
        newBuffer<uint32_t>(geom, RTC_BUFFER_TYPE_INDEX, RTC_FORMAT_UINT, cage.indices.size());
    // Embree's subdivision kernels load vertices four floats at a time and check all four are
    // finite: a 16-byte stride with a zero fourth component (as its tutorials' Vec3fa).
    auto* pos = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                            RTC_FORMAT_FLOAT3, 4 * sizeof(float),
                                                            cage.positions.size()));
    if (!faces || !idx || !pos) return geom;
    std::copy(cage.faceSizes.begin(), cage.faceSizes.end(), faces);
    std::copy(cage.indices.begin(), cage.indices.end(), idx);
    for (size_t i = 0; i < cage.positions.size(); ++i) {
        Vec3f p = bake ? bake->point(cage.positions[i]) : cage.positions[i];
        pos[4 * i] = p.x, pos[4 * i + 1] = p.y, pos[4 * i + 2] = p.z, pos[4 * i + 3] = 0;
    }
    // A mirroring transform reverses the winding of baked faces: reverse each face after its
    // first corner, which keeps the corner the face's parametrisation starts at.
    if (bake && bake->determinant() < 0) {
        uint32_t* face = idx;
        for (uint32_t n : cage.faceSizes) {
            std::reverse(face + 1, face + n);
            face += n;
        }
    }
    if (!cage.creaseEdges.empty()) {
        auto* edges = static_cast<uint32_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_EDGE_CREASE_INDEX, 0, RTC_FORMAT_UINT2,
                                    2 * sizeof(uint32_t), cage.creaseSharpness.size()));
        auto* weights = newBuffer<float>(geom, RTC_BUFFER_TYPE_EDGE_CREASE_WEIGHT, RTC_FORMAT_FLOAT,
                                         cage.creaseSharpness.size());
        if (!edges || !weights) return geom;
        std::copy(cage.creaseEdges.begin(), cage.creaseEdges.end(), edges);
        std::transform(cage.creaseSharpness.begin(), cage.creaseSharpness.end(), weights,
                       embreeSharpness);
    }
    if (!cage.cornerVertices.empty()) {
        auto* vertices = newBuffer<uint32_t>(geom, RTC_BUFFER_TYPE_VERTEX_CREASE_INDEX,
                                             RTC_FORMAT_UINT, cage.cornerVertices.size());
        auto* weights = newBuffer<float>(geom, RTC_BUFFER_TYPE_VERTEX_CREASE_WEIGHT,
                                         RTC_FORMAT_FLOAT, cage.cornerSharpness.size());
        if (!vertices || !weights) return geom;
        std::copy(cage.cornerVertices.begin(), cage.cornerVertices.end(), vertices);
        std::transform(cage.cornerSharpness.begin(), cage.cornerSharpness.end(), weights,
                       embreeSharpness);
    }
    // OpenSubdiv's holes are faces that are not drawn but still take part in the subdivision:
    // the faces around one are shaped as if it were there. Embree's hole buffer removes the face
    // from the topology instead, so its edges become boundaries and the surface around it
    // reaches out to a boundary curve (0.52 from OpenSubdiv's limit on the open prism, 2 high:
    // SubdivBoundary.*). So the hole stays a face to Embree, and the filters reject its hits.
    if (!cage.holes.empty()) {
        rec->holeFaces.assign(cage.faceSizes.size(), false);
        for (uint32_t f : cage.holes) rec->holeFaces[f] = true;
    }
    rtcSetGeometrySubdivisionMode(geom, 0, embreeBoundary(cage.boundary));
    if (!cage.uvs.empty() && !setFaceVaryingUvs(geom, cage, bake && bake->determinant() < 0))
        return geom;
    if (cage.pixelsPerSegment > 0 || cage.maxPixelError > 0)
        setEdgeLevels(geom, cage, idx, origin);
    else
        rtcSetGeometryTessellationRate(geom, cage.segmentsPerEdge);
    rec->subdivision = geom;
    rec->subdivisionUvs = !cage.uvs.empty();
    return geom;
}

// The uvs as Embree's vertex attribute 0 over a second index topology, the face-varying one,
// which rtcInterpolate then reads at hits. Topology 0 is the cage's vertices.
bool GeometryBuilder::setFaceVaryingUvs(RTCGeometry geom, const SubdivisionCage& cage,
                                        bool mirrored) {
    rtcSetGeometryTopologyCount(geom, 2);
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 1, RTC_FORMAT_UINT, sizeof(uint32_t), cage.uvIndices.size()));
    rtcSetGeometryVertexAttributeCount(geom, 1);
    // Four floats a vertex with the last two zero, as for positions: Embree's kernels load
    // attributes four floats at a time.
    auto* uv = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX_ATTRIBUTE,
                                                           0, RTC_FORMAT_FLOAT2, 4 * sizeof(float),
                                                           cage.uvs.size()));
    if (!idx || !uv) return false;
    std::copy(cage.uvIndices.begin(), cage.uvIndices.end(), idx);
    // Reversed with the vertex indices, so that each corner keeps its uv.
    if (mirrored) {
        uint32_t* face = idx;
        for (uint32_t n : cage.faceSizes) {
            std::reverse(face + 1, face + n);
            face += n;
        }
    }
    for (size_t i = 0; i < cage.uvs.size(); ++i)
        uv[4 * i] = cage.uvs[i].x, uv[4 * i + 1] = cage.uvs[i].y, uv[4 * i + 2] = 0,
               uv[4 * i + 3] = 0;
    rtcSetGeometryVertexAttributeTopology(geom, 0, 1);
    rtcSetGeometrySubdivisionMode(geom, 1, *embreeUvMode(cage.uvInterpolation));
    return true;
}

void GeometryBuilder::setEdgeLevels(RTCGeometry geom, const SubdivisionCage& cage,
                                    const uint32_t* indices, const ShapeOrigin& origin) {
    requireFootprint(origin);
    auto* levels =
        newBuffer<float>(geom, RTC_BUFFER_TYPE_LEVEL, RTC_FORMAT_FLOAT, cage.indices.size());
    if (!levels) return;
    const std::vector<float> perCorner = cageEdgeLevels(cage, indices, viewedFrom_, footprint_);
    std::copy(perCorner.begin(), perCorner.end(), levels);
}

void GeometryBuilder::requireFootprint(const ShapeOrigin& origin) const {
    if (!footprint_.known())
        throwError(origin.loc, "shape '" + origin.typeName +
                                   "': a tessellation rate in pixels needs a camera that "
                                   "reports its pixel footprint; give a fixed rate instead");
}

RTCGeometry GeometryBuilder::buildSpherePoint(const NativeGeometry& sphere,
                                              const Transform& renderFromObject,
                                              const ShapeOrigin& origin, GeometryRecord* rec) {
    double scale = 1;
    if (!uniformScale(renderFromObject, &scale))
        throwError(origin.loc, "shape '" + origin.typeName +
                                   "': Embree's native spheres need a transform without "
                                   "non-uniform scale or shear");
    rec->sphereCenter = renderFromObject.point(sphere.center);
    rec->sphereRadius = float(sphere.radius * scale);
    RTCGeometry g = rtcNewGeometry(dev_.handle(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    if (v) {
        v[0] = rec->sphereCenter.x, v[1] = rec->sphereCenter.y;
        v[2] = rec->sphereCenter.z, v[3] = rec->sphereRadius;
    }
    return g;
}

unsigned GeometryBuilder::attach(RTCScene target, RTCGeometry geom, GeometryRecord* rec) {
    rtcSetGeometryUserData(geom, rec);
    const bool holes = !rec->holeFaces.empty();
    if (rec->filtered || rec->cutout || holes)
        rtcSetGeometryOccludedFilterFunction(geom, &transmissionFilter);
    if (rec->cutout || holes) rtcSetGeometryIntersectFilterFunction(geom, &cutoutFilter);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(target, geom);
    rtcReleaseGeometry(geom);
    return id;
}

void GeometryBuilder::addRecord(unsigned id, std::unique_ptr<GeometryRecord> rec) {
    if (out_.records.size() <= id) out_.records.resize(id + 1);
    out_.records[id] = std::move(rec);
}

void GeometryBuilder::finish(const FileLoc& sceneLoc) {
    for (auto& rec : unboundedRecords_) {
        out_.unbounded.push_back(unsigned(out_.records.size()));
        out_.records.push_back(std::move(rec));
    }
    rtcCommitScene(out_.scene);
    dev_.check(sceneLoc);
}

}  // namespace

BuiltScene::~BuiltScene() {
    for (RTCScene s : childScenes) rtcReleaseScene(s);
    if (scene) rtcReleaseScene(scene);
}

std::unique_ptr<BuiltScene> buildScene(const SceneDescription& desc, bool robust) {
    auto built = std::make_unique<BuiltScene>();
    Device& dev = device();
    FileLoc sceneLoc{desc.file};
    dev.check(sceneLoc);
    built->scene = rtcNewScene(dev.handle());
    rtcSetSceneFlags(built->scene, robust ? RTC_SCENE_FLAG_ROBUST : RTC_SCENE_FLAG_NONE);
    PixelFootprint footprint;
    if (desc.camera)
        footprint = pixelFootprint(*desc.camera, desc.render.width, desc.render.height);
    GeometryBuilder builder(*built, footprint);
    for (const ShapeRecord& s : desc.shapes) builder.add(s);
    builder.finish(sceneLoc);
    return built;
}

}  // namespace glint::accel
