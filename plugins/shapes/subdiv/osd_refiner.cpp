// SPDX-License-Identifier: Apache-2.0
#include "osd_refiner.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
#include <unordered_map>
#include <vector>

namespace glint::shapes::subdiv {

namespace {

using namespace OpenSubdiv;

// The primvar type PrimvarRefiner interpolates.
struct Point {
    float x = 0, y = 0, z = 0;
    void Clear(void* = nullptr) { x = y = z = 0; }
    void AddWithWeight(const Point& src, float w) {
        x += w * src.x;
        y += w * src.y;
        z += w * src.z;
    }
    Vec3f vec() const { return {x, y, z}; }
};

Sdc::Options::VtxBoundaryInterpolation osdBoundary(SubdivisionCage::Boundary b) {
    switch (b) {
        case SubdivisionCage::Boundary::None:
            return Sdc::Options::VTX_BOUNDARY_NONE;
        case SubdivisionCage::Boundary::EdgeOnly:
            return Sdc::Options::VTX_BOUNDARY_EDGE_ONLY;
        case SubdivisionCage::Boundary::EdgeAndCorner:
            break;
    }
    return Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER;
}

// The primvar type of the uv channel.
struct Uv {
    float u = 0, v = 0;
    void Clear(void* = nullptr) { u = v = 0; }
    void AddWithWeight(const Uv& src, float w) {
        u += w * src.u;
        v += w * src.v;
    }
};

Sdc::Options::FVarLinearInterpolation osdUvInterpolation(SubdivisionCage::UvInterpolation m) {
    using Mode = SubdivisionCage::UvInterpolation;
    switch (m) {
        case Mode::None:
            return Sdc::Options::FVAR_LINEAR_NONE;
        case Mode::CornersOnly:
            return Sdc::Options::FVAR_LINEAR_CORNERS_ONLY;
        case Mode::CornersPlus1:
            return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1;
        case Mode::CornersPlus2:
            return Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2;
        case Mode::Boundaries:
            return Sdc::Options::FVAR_LINEAR_BOUNDARIES;
        case Mode::All:
            break;
    }
    return Sdc::Options::FVAR_LINEAR_ALL;
}

}  // namespace

std::unique_ptr<Far::TopologyRefiner> makeRefiner(const SubdivisionCage& cage) {
    // OpenSubdiv takes signed indices.
    std::vector<int> faceSizes(cage.faceSizes.begin(), cage.faceSizes.end());
    std::vector<int> indices(cage.indices.begin(), cage.indices.end());
    std::vector<int> creases(cage.creaseEdges.begin(), cage.creaseEdges.end());
    std::vector<int> corners(cage.cornerVertices.begin(), cage.cornerVertices.end());
    std::vector<int> holes(cage.holes.begin(), cage.holes.end());
    Far::TopologyDescriptor desc;
    desc.numVertices = int(cage.positions.size());
    desc.numFaces = int(faceSizes.size());
    desc.numVertsPerFace = faceSizes.data();
    desc.vertIndicesPerFace = indices.data();
    desc.numCreases = int(creases.size() / 2);
    desc.creaseVertexIndexPairs = creases.data();
    desc.creaseWeights = cage.creaseSharpness.data();
    desc.numCorners = int(corners.size());
    desc.cornerVertexIndices = corners.data();
    desc.cornerWeights = cage.cornerSharpness.data();
    desc.numHoles = int(holes.size());
    desc.holeIndices = holes.data();
    std::vector<int> uvIndices(cage.uvIndices.begin(), cage.uvIndices.end());
    Far::TopologyDescriptor::FVarChannel uvChannel;
    uvChannel.numValues = int(cage.uvs.size());
    uvChannel.valueIndices = uvIndices.data();
    if (!cage.uvs.empty()) {
        desc.numFVarChannels = 1;
        desc.fvarChannels = &uvChannel;
    }
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(osdBoundary(cage.boundary));
    options.SetFVarLinearInterpolation(osdUvInterpolation(cage.uvInterpolation));
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return std::unique_ptr<Far::TopologyRefiner>(
        Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, options)));
}

namespace {

// Whether the cage face a last-level face descends from touches the boundary: with
// Boundary::None those faces only shape their neighbours (as Embree's NO_BOUNDARY mode).
bool onBoundary(const Far::TopologyRefiner& refiner, int level, int face) {
    for (int l = level; l > 0; --l) face = refiner.GetLevel(l).GetFaceParentFace(face);
    const Far::TopologyLevel& cage = refiner.GetLevel(0);
    for (int e : cage.GetFaceEdges(face))
        if (cage.IsEdgeBoundary(e)) return true;
    return false;
}

// The uvs refined level by level (Far::PrimvarRefiner::InterpolateFaceVarying) and moved to
// their limit (LimitFaceVarying): the last level's face-varying values.
std::vector<Uv> limitUvs(const SubdivisionCage& cage, const Far::TopologyRefiner& refiner,
                         const Far::PrimvarRefiner& primvar) {
    std::vector<Uv> values(size_t(refiner.GetNumFVarValuesTotal(0)));
    for (size_t i = 0; i < cage.uvs.size(); ++i) values[i] = {cage.uvs[i].x, cage.uvs[i].y};
    Uv* src = values.data();
    const int level = refiner.GetMaxLevel();
    for (int l = 1; l <= level; ++l) {
        Uv* dst = src + refiner.GetLevel(l - 1).GetNumFVarValues(0);
        primvar.InterpolateFaceVarying(l, src, dst, 0);
        src = dst;
    }
    std::vector<Uv> limit(size_t(refiner.GetLevel(level).GetNumFVarValues(0)));
    primvar.LimitFaceVarying(src, limit, 0);
    return limit;
}

}  // namespace

TriangleMesh refineToLimit(const SubdivisionCage& cage, int level, const FileLoc& loc) {
    std::unique_ptr<Far::TopologyRefiner> refiner = makeRefiner(cage);
    if (!refiner) throwError(loc, "OpenSubdiv could not build the cage's topology");
    Far::TopologyRefiner::UniformOptions uniform(level);
    // Limit() needs the last level's full topology (its vertices' neighbourhoods).
    uniform.fullTopologyInLastLevel = true;
    refiner->RefineUniform(uniform);

    std::vector<Point> vertices(size_t(refiner->GetNumVerticesTotal()));
    for (size_t i = 0; i < cage.positions.size(); ++i)
        vertices[i] = {cage.positions[i].x, cage.positions[i].y, cage.positions[i].z};
    Far::PrimvarRefiner primvar(*refiner);
    Point* src = vertices.data();
    for (int l = 1; l <= level; ++l) {
        Point* dst = src + refiner->GetLevel(l - 1).GetNumVertices();
        primvar.Interpolate(l, src, dst);
        src = dst;
    }
    const Far::TopologyLevel& last = refiner->GetLevel(level);
    size_t n = size_t(last.GetNumVertices());
    std::vector<Point> limit(n), du(n), dv(n);
    primvar.Limit(src, limit, du, dv);
    const bool hasUvs = !cage.uvs.empty();
    std::vector<Uv> uvLimit = hasUvs ? limitUvs(cage, *refiner, primvar) : std::vector<Uv>{};

    // Area-weighted face normals of the refined faces around each vertex: they say which side
    // of the limit tangent plane is out, and stand in where the tangents degenerate.
    std::vector<Vec3f> faceSum(n);
    // The last level's rendered quads, by vertex and (with uvs) by face-varying value.
    std::vector<int> quads;
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        if (last.IsFaceHole(f)) continue;
        if (cage.boundary == SubdivisionCage::Boundary::None && onBoundary(*refiner, level, f))
            continue;
        Far::ConstIndexArray q = last.GetFaceVertices(f);
        quads.push_back(f);
        // Catmull-Clark faces are quads from level 1 on.
        Vec3f area = cross(limit[size_t(q[2])].vec() - limit[size_t(q[0])].vec(),
                           limit[size_t(q[3])].vec() - limit[size_t(q[1])].vec());
        for (int v : q) faceSum[size_t(v)] = faceSum[size_t(v)] + area;
    }
    if (quads.empty()) throwError(loc, "every face of the cage is a hole");
    std::vector<Vec3f> normals(n);
    bool allNormals = true;
    for (size_t i = 0; i < n; ++i) {
        Vec3f normal = cross(du[i].vec(), dv[i].vec());
        if (dot(normal, faceSum[i]) < 0) normal = -normal;
        float len = length(normal);
        if (!(len > 0)) {
            normal = faceSum[i];
            len = length(normal);
        }
        // A vertex no rendered face uses (inside a hole) needs none; any other without a
        // direction sends the mesh back to geometric normals, as mesh shapes do.
        if (len > 0)
            normals[i] = normal / len;
        else
            allNormals = allNormals && faceSum[i] == Vec3f{};
    }

    TriangleMesh mesh;
    // A mesh vertex per refined vertex, or with uvs per pair of a refined vertex and a uv of
    // it: across a uv seam one point of the surface has two uvs, and the triangles on either
    // side each take their own.
    std::unordered_map<uint64_t, uint32_t> vertexOf;
    auto meshVertex = [&](int v, int uv) {
        uint64_t key = uint64_t(uint32_t(v)) << 32 | uint32_t(hasUvs ? uv : 0);
        auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(mesh.positions.size()));
        if (inserted) {
            mesh.positions.push_back(limit[size_t(v)].vec());
            if (allNormals) mesh.normals.push_back(normals[size_t(v)]);
            if (hasUvs) mesh.uvs.push_back({uvLimit[size_t(uv)].u, uvLimit[size_t(uv)].v});
        }
        return it->second;
    };
    for (int f : quads) {
        Far::ConstIndexArray q = last.GetFaceVertices(f);
        Far::ConstIndexArray fv = hasUvs ? last.GetFaceFVarValues(f, 0) : q;
        uint32_t a = meshVertex(q[0], fv[0]), b = meshVertex(q[1], fv[1]),
                 c = meshVertex(q[2], fv[2]), d = meshVertex(q[3], fv[3]);
        mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
    return mesh;
}

}  // namespace glint::shapes::subdiv
