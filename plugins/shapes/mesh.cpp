// SPDX-License-Identifier: Apache-2.0
/**
 * mesh — triangle mesh, intersected natively by Embree.
 *
 * | parameter | type    | default | meaning                                                  |
 * |-----------|---------|---------|----------------------------------------------------------|
 * | file      | path    | ""      | Wavefront OBJ file (v, vt, vn, f; polygons are fanned)    |
 * | positions | vec3[]  | []      | inline vertex positions (flat or [[x,y,z], ...])         |
 * | indices   | int[]   | []      | three vertex indices per triangle, counter-clockwise     |
 * | normals   | vec3[]  | []      | optional per-vertex shading normals                      |
 * | uvs       | float[] | []      | optional per-vertex texture coordinates (u, v pairs)     |
 * | uvs1      | float[] | []      | optional second set of texture coordinates (pairs)      |
 * | colours   | vec3[]  | []      | optional per-vertex colours, multiplied into base colours |
 * | alphas    | float[] | []      | optional per-vertex coverage (needs colours)             |
 * | tangents  | float[] | []      | optional per-vertex tangents (x, y, z, sign quadruples)  |
 *
 * Tangents (glTF's TANGENT) are the frame normal maps were baked in: x, y, z along dp/du, the
 * sign -1 or 1 making the bitangent cross(normal, tangent) * sign (-1 where the uv layout is
 * mirrored). They are interpolated barycentrically at each hit (SurfaceHit::tangent) and made
 * orthogonal to the shading normal by the material; without them a normal map's frame is each
 * triangle's dp/du, which a map baked against smoothed (MikkTSpace) tangents shows as facets.
 *
 * Vertex colours (glTF's COLOR_0) are interpolated barycentrically at each hit; the pbr material
 * multiplies them into its base colour and the alphas into its coverage, as glTF does.
 *
 * Give either `file` or `positions` + `indices`. A mesh is an asset: placed more than once --
 * "instances" in the scene, or several shapes naming the same file, which the scene builder
 * recognises as one asset -- it is built once and instanced by Embree.
 */
#include <glint/glint.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>

namespace {

using glint::FileLoc;
using glint::Vec3f;

// Reads the OBJ subset meshes need. Faces reference (v, vt, vn) triples; each distinct triple
// becomes one vertex, since Embree has one index per corner.
//
// An OBJ file declares no counts, so what it will take is held to the memory budget as it grows:
// each line's arrays are priced at twice their size (the most a vector's next growth reaches),
// and the first line past the budget is the error, before its growth is allocated.
glint::TriangleMesh readObj(const std::string& path, const FileLoc& paramLoc) {
    std::ifstream in(path);
    if (!in)
        glint::throwError(paramLoc,
                          "cannot open mesh file '" + path + "': " + std::strerror(errno));
    std::vector<Vec3f> v, vn;
    std::vector<glint::Vec2f> vt;
    std::map<std::tuple<int, int, int>, uint32_t> vertexOf;
    glint::TriangleMesh mesh;
    bool anyNormals = false, anyUvs = false;
    std::string line;
    int lineNo = 0;
    auto fail = [&](int column, const std::string& message) {
        glint::throwError(FileLoc{path, lineNo, column}, message);
    };
    // Reads between `least` and `most` numbers; returns how many. Non-finite values are errors:
    // Embree would silently drop the triangles that use them.
    auto parseFloats = [&](const char* p, const char* end, float* out, int least, int most) {
        int n = 0;
        for (; n < most; ++n) {
            while (p < end && (*p == ' ' || *p == '\t')) ++p;
            if (p == end) break;
            const char* start = p;
            if (*p == '+') ++p;  // from_chars takes no leading '+'
            auto [next, ec] = std::from_chars(p, end, out[n]);
            int column = int(start - line.data()) + 1;
            if (ec == std::errc::result_out_of_range) fail(column, "number out of float range");
            if (ec != std::errc()) fail(column, "expected a number");
            if (!std::isfinite(out[n])) fail(column, "number is not finite");
            p = next;
        }
        if (n < least)
            fail(int(p - line.data()) + 1, "expected " + std::to_string(least) + " numbers");
        return n;
    };
    const uint64_t budget = glint::memoryBudget();
    // A map node: the key and value, and the red-black tree's three links and colour.
    constexpr uint64_t kMapNodeBytes =
        sizeof(std::pair<const std::tuple<int, int, int>, uint32_t>) + 4 * sizeof(void*);
    auto heldBytes = [&] {
        const uint64_t vectors =
            v.size() * sizeof(Vec3f) + vn.size() * sizeof(Vec3f) +
            vt.size() * sizeof(glint::Vec2f) +
            mesh.positions.size() * (2 * sizeof(Vec3f) + sizeof(glint::Vec2f)) +
            mesh.indices.size() * sizeof(uint32_t);
        return 2 * vectors + vertexOf.size() * kMapNodeBytes;
    };
    while (std::getline(in, line)) {
        ++lineNo;
        if (const uint64_t held = heldBytes(); held > budget)
            fail(1, glint::memoryBudgetExceeded(
                        held, "mesh file '" + path + "' up to line " + std::to_string(lineNo)));
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const char* p = line.data();
        const char* end = p + line.size();
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
        if (p == end || *p == '#') continue;
        const char* word = p;
        while (p < end && *p != ' ' && *p != '\t') ++p;
        std::string_view kw(word, size_t(p - word));
        if (kw == "v") {
            float xyz[4];
            parseFloats(p, end, xyz, 3, 4);  // an optional w is ignored
            v.push_back({xyz[0], xyz[1], xyz[2]});
        } else if (kw == "vn") {
            float xyz[3];
            parseFloats(p, end, xyz, 3, 3);
            vn.push_back({xyz[0], xyz[1], xyz[2]});
        } else if (kw == "vt") {
            float uvw[3] = {0, 0, 0};
            parseFloats(p, end, uvw, 1, 3);  // v and w are optional
            vt.push_back({uvw[0], uvw[1]});
        } else if (kw == "f") {
            std::vector<uint32_t> corners;
            while (p < end) {
                while (p < end && (*p == ' ' || *p == '\t')) ++p;
                if (p == end) break;
                int column = int(p - line.data()) + 1;
                int idx[3] = {0, 0, 0};
                for (int k = 0; k < 3 && p < end && *p != ' ' && *p != '\t'; ++k) {
                    if (*p == '/') {
                        ++p;
                        continue;
                    }
                    auto [next, ec] = std::from_chars(p, end, idx[k]);
                    if (ec != std::errc()) fail(column, "bad face index");
                    p = next;
                    if (p < end && *p == '/') ++p;
                }
                if (p < end && *p != ' ' && *p != '\t')
                    fail(column, "a face corner is v, v/vt, v//vn or v/vt/vn");
                auto resolve = [&](int i, size_t count, const char* what) -> int {
                    if (i == 0) return -1;
                    int r = i > 0 ? i - 1 : int(count) + i;  // negative: relative to the end
                    if (r < 0 || size_t(r) >= count)
                        fail(column, std::string(what) + " index " + std::to_string(i) +
                                         " is out of range (" + std::to_string(count) +
                                         " defined)");
                    return r;
                };
                int vi = resolve(idx[0], v.size(), "vertex");
                if (vi < 0) fail(column, "face corner has no vertex index");
                int ti = resolve(idx[1], vt.size(), "texture coordinate");
                int ni = resolve(idx[2], vn.size(), "normal");
                auto key = std::make_tuple(vi, ti, ni);
                auto [it, inserted] = vertexOf.try_emplace(key, uint32_t(mesh.positions.size()));
                if (inserted) {
                    mesh.positions.push_back(v[size_t(vi)]);
                    mesh.normals.push_back(ni >= 0 ? vn[size_t(ni)] : Vec3f{});
                    mesh.uvs.push_back(ti >= 0 ? vt[size_t(ti)] : glint::Vec2f{});
                    anyNormals |= ni >= 0;
                    anyUvs |= ti >= 0;
                }
                corners.push_back(it->second);
            }
            if (corners.size() < 3) fail(1, "a face needs at least 3 corners");
            for (size_t k = 1; k + 1 < corners.size(); ++k)
                mesh.indices.insert(mesh.indices.end(), {corners[0], corners[k], corners[k + 1]});
        }
        // Other statements (o, g, s, usemtl, mtllib) carry nothing a mesh shape uses.
    }
    if (mesh.indices.empty()) glint::throwError(FileLoc{path}, "mesh file has no faces");
    if (!anyNormals) mesh.normals.clear();
    if (!anyUvs) mesh.uvs.clear();
    return mesh;
}

// Unit shading normals, or none: a zero normal cannot be shaded with, so one of them sends the
// whole mesh back to geometric normals.
void normaliseNormals(glint::TriangleMesh& mesh) {
    for (Vec3f& n : mesh.normals) {
        float len = glint::length(n);
        if (!(len > 0)) {
            mesh.normals.clear();
            return;
        }
        n = n / len;
    }
}

std::shared_ptr<const glint::TriangleMesh> loadObj(const std::string& path,
                                                   const FileLoc& paramLoc) {
    auto mesh = std::make_shared<glint::TriangleMesh>(readObj(path, paramLoc));
    normaliseNormals(*mesh);
    return mesh;
}

class Mesh final : public glint::Shape {
  public:
    explicit Mesh(std::shared_ptr<const glint::TriangleMesh> mesh) : mesh_(std::move(mesh)) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc& loc) {
        std::string file = params.getPath("file");
        std::vector<Vec3f> positions = params.getVec3s("positions");
        std::vector<int> indices = params.getInts("indices");
        std::vector<Vec3f> normals = params.getVec3s("normals");
        std::vector<float> uvs = params.getFloats("uvs");
        std::vector<float> uvs1 = params.getFloats("uvs1");
        std::vector<Vec3f> colours = params.getVec3s("colours");
        std::vector<float> alphas = params.getFloats("alphas");
        std::vector<float> tangents = params.getFloats("tangents");
        glint::TriangleMesh mesh;
        if (!file.empty()) {
            for (const char* inline_ : {"positions", "indices", "normals", "uvs", "uvs1", "colours",
                                        "alphas", "tangents"})
                if (params.given(inline_))
                    params.error(inline_, "give either \"file\" or inline arrays, not both");
            return new Mesh(loadObj(file, params.loc("file")));
        } else {
            if (positions.empty()) glint::throwError(loc, "mesh needs \"file\" or \"positions\"");
            if (indices.empty() || indices.size() % 3 != 0)
                params.error("indices", "needs three indices per triangle, got " +
                                            std::to_string(indices.size()));
            for (size_t i = 0; i < indices.size(); ++i)
                if (indices[i] < 0 || size_t(indices[i]) >= positions.size())
                    params.error("indices", "index " + std::to_string(indices[i]) + " (entry " +
                                                std::to_string(i) +
                                                ") is out of range: the mesh has " +
                                                std::to_string(positions.size()) + " vertices");
            if (!normals.empty() && normals.size() != positions.size())
                params.error("normals", "needs one normal per vertex (" +
                                            std::to_string(positions.size()) + "), got " +
                                            std::to_string(normals.size()));
            if (!uvs.empty() && uvs.size() != 2 * positions.size())
                params.error("uvs", "needs one (u, v) pair per vertex");
            if (!uvs1.empty() && uvs1.size() != 2 * positions.size())
                params.error("uvs1", "needs one (u, v) pair per vertex");
            if (!colours.empty() && colours.size() != positions.size())
                params.error("colours", "needs one colour per vertex (" +
                                            std::to_string(positions.size()) + "), got " +
                                            std::to_string(colours.size()));
            if (!alphas.empty() && alphas.size() != positions.size())
                params.error("alphas", "needs one alpha per vertex (" +
                                           std::to_string(positions.size()) + "), got " +
                                           std::to_string(alphas.size()));
            if (!alphas.empty() && colours.empty())
                params.error("alphas", "needs \"colours\" as well");
            if (!tangents.empty() && tangents.size() != 4 * positions.size())
                params.error("tangents", "needs four numbers (x, y, z, sign) per vertex (" +
                                             std::to_string(4 * positions.size()) + "), got " +
                                             std::to_string(tangents.size()));
            for (size_t i = 0; i < tangents.size(); ++i) {
                if (!std::isfinite(tangents[i]))
                    params.error("tangents", "entry " + std::to_string(i) + " is not finite");
                if (i % 4 == 3 && tangents[i] != 1 && tangents[i] != -1)
                    params.error("tangents", "the sign of vertex " + std::to_string(i / 4) +
                                                 " (entry " + std::to_string(i) +
                                                 ") must be -1 or 1");
            }
            // A vertex colour outside 0..1 would make a base colour reflect more than it receives.
            for (const Vec3f& c : colours)
                if (!(c.x >= 0 && c.x <= 1 && c.y >= 0 && c.y <= 1 && c.z >= 0 && c.z <= 1))
                    params.error("colours", "each component must be in 0..1");
            for (float a : alphas)
                if (!(a >= 0 && a <= 1)) params.error("alphas", "each must be in 0..1");
            // The mesh's own arrays, which Embree's buffers and BVH then follow.
            const uint64_t bytes = glint::bytesFor(positions.size(), 2 * sizeof(Vec3f)) +
                                   glint::bytesFor(uvs.size() + uvs1.size(), sizeof(float)) +
                                   glint::bytesFor(colours.size(), sizeof(glint::Colour)) +
                                   glint::bytesFor(alphas.size(), sizeof(float)) +
                                   glint::bytesFor(tangents.size(), sizeof(float)) +
                                   glint::bytesFor(indices.size(), sizeof(uint32_t));
            const std::string refused = glint::memoryBudgetExceeded(
                bytes, "a mesh of " + std::to_string(positions.size()) + " vertices and " +
                           std::to_string(indices.size() / 3) + " triangles");
            if (!refused.empty()) params.error("positions", refused);
            mesh.positions = std::move(positions);
            mesh.indices.assign(indices.begin(), indices.end());
            mesh.normals = std::move(normals);
            for (size_t i = 0; i + 1 < uvs.size(); i += 2) mesh.uvs.push_back({uvs[i], uvs[i + 1]});
            for (size_t i = 0; i + 1 < uvs1.size(); i += 2)
                mesh.uvs1.push_back({uvs1[i], uvs1[i + 1]});
            for (const Vec3f& c : colours) mesh.colours.emplace_back(c.x, c.y, c.z);
            mesh.alphas = std::move(alphas);
            for (size_t i = 0; i + 3 < tangents.size(); i += 4)
                mesh.tangents.push_back(
                    {{tangents[i], tangents[i + 1], tangents[i + 2]}, tangents[i + 3]});
        }
        normaliseNormals(mesh);
        return new Mesh(std::make_shared<glint::TriangleMesh>(std::move(mesh)));
    }

    glint::NativeGeometry nativeGeometry() const override {
        return glint::NativeGeometry::triangles(mesh_.get());
    }

  private:
    std::shared_ptr<const glint::TriangleMesh> mesh_;
};

constexpr glint::ParamSpec kParams[] = {
    {"file", glint::ParamType::Path, "\"\"", "Wavefront OBJ file"},
    {"positions", glint::ParamType::Vec3Array, "[]", "inline vertex positions"},
    {"indices", glint::ParamType::IntArray, "[]", "three vertex indices per triangle"},
    {"normals", glint::ParamType::Vec3Array, "[]", "per-vertex shading normals"},
    {"uvs", glint::ParamType::FloatArray, "[]", "per-vertex (u, v) pairs"},
    {"uvs1", glint::ParamType::FloatArray, "[]", "per-vertex second set of (u, v) pairs"},
    {"colours", glint::ParamType::Vec3Array, "[]", "per-vertex colours, each component 0..1"},
    {"alphas", glint::ParamType::FloatArray, "[]", "per-vertex coverage 0..1 (with colours)"},
    {"tangents", glint::ParamType::FloatArray, "[]", "per-vertex (x, y, z, sign) tangents"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "mesh", "triangle mesh (native Embree triangles)", kParams,
             Mesh::create)
