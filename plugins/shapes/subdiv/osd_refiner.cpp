// SPDX-License-Identifier: Apache-2.0
#include "osd_refiner.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <memory>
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
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(osdBoundary(cage.boundary));
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    return std::unique_ptr<Far::TopologyRefiner>(
        Factory::Create(desc, Factory::Options(Sdc::SCHEME_CATMARK, options)));
}

// Whether the cage face a last-level face descends from touches the boundary: with
// Boundary::None those faces only shape their neighbours (as Embree's NO_BOUNDARY mode).
bool onBoundary(const Far::TopologyRefiner& refiner, int level, int face) {
    for (int l = level; l > 0; --l) face = refiner.GetLevel(l).GetFaceParentFace(face);
    const Far::TopologyLevel& cage = refiner.GetLevel(0);
    for (int e : cage.GetFaceEdges(face))
        if (cage.IsEdgeBoundary(e)) return true;
    return false;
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

    TriangleMesh mesh;
    mesh.positions.resize(n);
    for (size_t i = 0; i < n; ++i) mesh.positions[i] = limit[i].vec();
    // Area-weighted face normals of the refined faces around each vertex: they say which side
    // of the limit tangent plane is out, and stand in where the tangents degenerate.
    std::vector<Vec3f> faceSum(n);
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        if (last.IsFaceHole(f)) continue;
        if (cage.boundary == SubdivisionCage::Boundary::None && onBoundary(*refiner, level, f))
            continue;
        Far::ConstIndexArray q = last.GetFaceVertices(f);
        // Catmull-Clark faces are quads from level 1 on.
        uint32_t a = uint32_t(q[0]), b = uint32_t(q[1]), c = uint32_t(q[2]), d = uint32_t(q[3]);
        mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
        Vec3f area =
            cross(mesh.positions[c] - mesh.positions[a], mesh.positions[d] - mesh.positions[b]);
        for (uint32_t v : {a, b, c, d}) faceSum[v] = faceSum[v] + area;
    }
    mesh.normals.resize(n);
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
            mesh.normals[i] = normal / len;
        else
            allNormals = allNormals && faceSum[i] == Vec3f{};
    }
    if (!allNormals) mesh.normals.clear();
    if (mesh.indices.empty()) throwError(loc, "every face of the cage is a hole");
    return mesh;
}

}  // namespace glint::shapes::subdiv
