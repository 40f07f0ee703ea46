// SPDX-License-Identifier: Apache-2.0
#include "cage_check.h"

#include <cmath>
#include <string>
#include <unordered_map>

namespace glint::shapes::subdiv {

namespace {

uint64_t edgeKey(uint32_t a, uint32_t b) {
    return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
}

// The faces that use an undirected edge, and the direction the first one runs along it.
struct EdgeUse {
    int faces = 0;
    uint32_t firstFace = 0;
    bool firstForward = true;
};

// Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::to_string(a).
std::string edgeName(uint32_t a, uint32_t b) {
    std::string name = "(";
    name += std::to_string(a);
    name += ", ";
    name += std::to_string(b);
    name += ")";
    return name;
}

void checkSharpness(const std::vector<float>& sharpness, size_t count, const FileLoc& loc,
                    const char* what) {
    if (sharpness.size() != count)
        throwError(loc, std::string("needs one sharpness per ") + what + " (" +
                            std::to_string(count) + "), got " + std::to_string(sharpness.size()));
    for (size_t i = 0; i < sharpness.size(); ++i)
        if (!(std::isfinite(sharpness[i]) && sharpness[i] >= 0))
            throwError(loc, "sharpness " + std::to_string(i) + " is not a finite number >= 0 (" +
                                std::to_string(SubdivisionCage::kInfiniteSharpness) +
                                " or more is infinitely sharp)");
}

}  // namespace

void checkCage(const SubdivisionCage& cage, const CageLocations& where, uint32_t maxFaceSize) {
    const size_t nv = cage.positions.size();
    if (nv == 0) throwError(where.positions, "the cage has no vertices");
    for (size_t i = 0; i < nv; ++i) {
        const Vec3f& p = cage.positions[i];
        if (!std::isfinite(p.x + p.y + p.z))
            throwError(where.positions, "vertex " + std::to_string(i) + " is not finite");
    }
    auto faceLoc = [&](size_t f) -> const FileLoc& {
        return f < where.faceLines.size() ? where.faceLines[f] : where.indices;
    };
    if (cage.faceSizes.empty()) throwError(where.indices, "the cage has no faces");
    size_t corners = 0;
    for (size_t f = 0; f < cage.faceSizes.size(); ++f) {
        uint32_t n = cage.faceSizes[f];
        if (n < 3 || n > maxFaceSize)
            throwError(f < where.faceLines.size() ? where.faceLines[f] : where.faceSizes,
                       "face " + std::to_string(f) + " has " + std::to_string(n) +
                           " corners; faces take 3 to " + std::to_string(maxFaceSize));
        corners += n;
    }
    if (corners != cage.indices.size())
        throwError(where.indices, "the faces have " + std::to_string(corners) +
                                      " corners in all, but " +
                                      std::to_string(cage.indices.size()) + " indices are given");

    // Every edge of a manifold cage borders one face (a boundary) or two that run along it in
    // opposite directions; OpenSubdiv would subdivide anything else as a non-manifold feature
    // Embree does not share, and the two renderers would disagree.
    std::unordered_map<uint64_t, EdgeUse> edges;
    size_t first = 0;
    for (uint32_t f = 0; f < cage.faceSizes.size(); ++f) {
        uint32_t n = cage.faceSizes[f];
        const uint32_t* face = cage.indices.data() + first;
        for (uint32_t k = 0; k < n; ++k)
            if (face[k] >= nv)
                throwError(faceLoc(f),
                           "face " + std::to_string(f) + " uses vertex " + std::to_string(face[k]) +
                               ", out of range (the cage has " + std::to_string(nv) + " vertices)");
        for (uint32_t k = 0; k < n; ++k)
            for (uint32_t j = k + 1; j < n; ++j)
                if (face[k] == face[j])
                    throwError(faceLoc(f), "face " + std::to_string(f) + " uses vertex " +
                                               std::to_string(face[k]) + " twice");
        for (uint32_t k = 0; k < n; ++k) {
            uint32_t a = face[k], b = face[(k + 1) % n];
            EdgeUse& use = edges[edgeKey(a, b)];
            bool forward = a < b;
            if (use.faces == 0) {
                use.firstFace = f;
                use.firstForward = forward;
            } else if (use.faces == 1 && use.firstForward == forward) {
                throwError(faceLoc(f), "faces " + std::to_string(use.firstFace) + " and " +
                                           std::to_string(f) + " run along edge " + edgeName(a, b) +
                                           " in the same direction: their orientations "
                                           "disagree, or a face is repeated");
            } else if (use.faces >= 2) {
                throwError(faceLoc(f), "edge " + edgeName(a, b) + " of face " + std::to_string(f) +
                                           " is shared by more than two faces: the cage is "
                                           "non-manifold there");
            }
            ++use.faces;
        }
        first += n;
    }

    if (cage.creaseEdges.size() % 2 != 0)
        throwError(where.creases, "needs pairs of vertex indices, got " +
                                      std::to_string(cage.creaseEdges.size()) + " indices");
    for (size_t i = 0; i + 1 < cage.creaseEdges.size(); i += 2) {
        uint32_t a = cage.creaseEdges[i], b = cage.creaseEdges[i + 1];
        if (a >= nv || b >= nv || !edges.count(edgeKey(a, b)))
            throwError(where.creases, "crease " + std::to_string(i / 2) + " " + edgeName(a, b) +
                                          " is not an edge of the cage");
    }
    checkSharpness(cage.creaseSharpness, cage.creaseEdges.size() / 2, where.creaseSharpness,
                   "crease");
    for (size_t i = 0; i < cage.cornerVertices.size(); ++i)
        if (cage.cornerVertices[i] >= nv)
            throwError(where.corners, "corner " + std::to_string(i) + " names vertex " +
                                          std::to_string(cage.cornerVertices[i]) +
                                          ", out of range (the cage has " + std::to_string(nv) +
                                          " vertices)");
    checkSharpness(cage.cornerSharpness, cage.cornerVertices.size(), where.cornerSharpness,
                   "corner");
    for (uint32_t h : cage.holes)
        if (h >= cage.faceSizes.size())
            throwError(where.holes, "hole " + std::to_string(h) + " is not a face (the cage has " +
                                        std::to_string(cage.faceSizes.size()) + ")");
    checkUvs(cage, where);
}

void checkUvs(const SubdivisionCage& cage, const CageLocations& where) {
    // As ParamDict::error names a parameter: the arrays are the shape's, not the cage file's.
    const std::string kUvsKey = "parameter 'uvs' of 'subdiv': ";
    const std::string kUvIndicesKey = "parameter 'uv_indices' of 'subdiv': ";
    for (size_t i = 0; i < cage.uvs.size(); ++i)
        if (!std::isfinite(cage.uvs[i].x + cage.uvs[i].y))
            throwError(where.uvs, kUvsKey + ("uv " + std::to_string(i) + " is not finite"));
    if (cage.uvs.empty()) {
        if (!cage.uvIndices.empty())
            throwError(where.uvIndices, kUvIndicesKey + "indexes uvs, but no \"uvs\" are given");
        return;
    }
    if (cage.uvIndices.size() != cage.indices.size())
        throwError(where.uvIndices, kUvIndicesKey + "needs one uv index per face corner (" +
                                        std::to_string(cage.indices.size()) + "), got " +
                                        std::to_string(cage.uvIndices.size()));
    size_t first = 0;
    for (size_t f = 0; f < cage.faceSizes.size(); ++f) {
        for (uint32_t k = 0; k < cage.faceSizes[f]; ++k) {
            uint32_t i = cage.uvIndices[first + k];
            if (i >= cage.uvs.size())
                throwError(where.uvIndices, kUvIndicesKey + "face " + std::to_string(f) +
                                                " uses uv " + std::to_string(i) +
                                                ", out of range (" +
                                                std::to_string(cage.uvs.size()) + " uvs)");
        }
        first += cage.faceSizes[f];
    }
}

}  // namespace glint::shapes::subdiv
