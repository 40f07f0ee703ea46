// SPDX-License-Identifier: Apache-2.0
/**
 * subdiv — Catmull-Clark subdivision surface of a control cage.
 *
 * | parameter          | type    | default           | meaning                                    |
 * |--------------------|---------|-------------------|--------------------------------------------|
 * | file               | path    | ""                | Wavefront OBJ cage (v, vt and f)           |
 * | positions          | vec3[]  | []                | inline cage vertices                       |
 * | face_sizes         | int[]   | []                | corners per face; empty: all quads         |
 * | indices            | int[]   | []                | faces' vertex indices, counter-clockwise   |
 * | creases            | int[]   | []                | vertex pairs of sharpened edges            |
 * | crease_sharpness   | float[] | []                | per crease or one for all; >= 10: infinite |
 * | corners            | int[]   | []                | sharpened vertices                         |
 * | corner_sharpness   | float[] | []                | per corner or one for all; >= 10: infinite |
 * | holes              | int[]   | []                | faces left out of the surface              |
 * | boundary           | string  | "edge_and_corner" | "none", "edge_only", "edge_and_corner"     |
 * | uvs                | float[] | []                | face-varying texture coordinates, (u, v)   |
 * | uv_indices         | int[]   | []                | per face corner, as indices; empty: uvs    |
 * |                    |         |                   | per cage vertex                            |
 * | uv_interpolation   | string  | "all"             | "none", "corners_only", "corners_plus1",   |
 * |                    |         |                   | "corners_plus2", "boundaries", "all"       |
 * | method             | string  | "embree"          | "embree" (native), "osd" (OpenSubdiv's     |
 * |                    |         |                   | triangles), "auto" (the cheaper of the two |
 * |                    |         |                   | for max_pixel_error) or "limit" (exact)    |
 * | rate               | float   | 8                 | embree: segments per edge (1 to 4096)      |
 * | pixels_per_segment | float   | 0                 | embree: > 0: rate from size on screen      |
 * | level              | int     | 3                 | osd: refinement level (1 to 8)             |
 * | refinement         | string  | "uniform"         | osd: "uniform" or "adaptive"               |
 * | patch_segments     | int     | 1                 | osd adaptive: segments per patch side      |
 * | max_pixel_error    | float   | 0.5               | auto: largest distance from the limit, px  |
 *
 * Give either `file` or `positions` + `indices`; the sharpness, corner and hole arrays index the
 * cage either way. A glTF primitive whose extras hold "glint_subdiv" is imported as this shape
 * (renderer/scene/gltf_subdiv.h: its triangles, or the polygons `face_sizes` says they fan).
 * `boundary` is OpenSubdiv's vertex boundary interpolation (Embree's NO_BOUNDARY,
 * SMOOTH_BOUNDARY and PIN_CORNERS; Embree's smooth corners of one face are not OpenSubdiv's
 * "edge_only" ones, up to 0.8% of a one-quad cage off). Holes are OpenSubdiv's: faces not drawn
 * whose neighbours are shaped as if they were (Embree gets them as faces, their hits filtered).
 *
 * "embree" hands the cage to Embree's native subdivision geometry, tessellated at `rate`
 * segments along every edge (one rate for the whole cage, so a shared edge is diced alike on
 * both sides: no cracks), or with `pixels_per_segment` at as many segments along each cage edge
 * as make each that many pixels of the image where the edge comes nearest the camera (one rate
 * per edge, crack-free as well); faces take 3 to 15 corners.
 * "osd" refines the cage with OpenSubdiv Far uniformly to `level`, moves every vertex to its
 * limit position with its limit normal, and renders the triangles as a `mesh` would (area
 * lights included). With `"refinement": "adaptive"` it refines feature-adaptively instead
 * (Far::TopologyRefiner::RefineAdaptive to `level`: only the faces about extraordinary
 * vertices and semi-sharp creases are refined, to `level`; infinitely sharp creases are exact
 * patches), and dices every patch of the resulting Far::PatchTable into `patch_segments`
 * segments a side at limit positions and normals. Patches shrink by half a level towards a
 * feature, so the triangles do; a side shared with two patches of the next level takes twice
 * the segments, so the mesh is crack-free. Near a feature, level L with one segment per patch
 * has uniform level L's vertices; away from one a regular face stays one patch, so it takes far
 * fewer triangles. A cage is an asset as meshes are: placed more than once it is built once
 * and instanced by Embree.
 *
 * "auto" is "embree" at the cheapest rate per edge that keeps the dicing within
 * `max_pixel_error` pixels of the limit surface by an a-priori model: a cell of side s on a
 * surface whose largest principal curvature is k lies within k s^2 / 4 of it (the sagitta of
 * its diagonal), so an edge of length L where a pixel is w wide (where the edge comes nearest
 * the camera) takes L / sqrt(4 e w / k) segments. k is measured on OpenSubdiv's limit surface
 * (its patch table isolated to level 3, 16 points inside each patch, the larger of an edge's
 * two faces'). An edge of a face that is not a quad also takes twice what the inner edge from
 * its midpoint to the face's centre needs: Embree dices such a face as one quad per corner,
 * whose inner edges take half the level of the cage edge they start from. The shape also
 * offers the host OpenSubdiv's uniform refinement (made when asked for, up to the deepest
 * level the memory budget holds), and the host, which knows the camera, renders it instead
 * where the shallowest level whose 2^level segments reach every edge's rate is estimated to
 * take less memory than Embree's grids at those rates (a model fitted to Embree's memory:
 * README, tools/chart-subdiv); `glint render` says which way each such shape took.
 *
 * "limit" is for measuring the others against: the limit surface itself, as user geometry of
 * one primitive per patch of OpenSubdiv's feature-adaptive table (isolated to level 10,
 * OpenSubdiv's deepest: the Gregory patches closing extraordinary vertices there span 2^-10 of
 * a face), each bounded by its control hull and intersected by Newton's method on
 * o + t d = S(u, v) in double from the crossings of an 8 x 8 dicing of the patch (or, where
 * none converges, from the dicing's point nearest the ray). Newton stops once the residual is
 * down to the evaluation's own rounding bound; a start that diverges, stalls past 24 steps or
 * converges outside the patch gives way to the next, and the nearest converged root is the
 * hit. Its point is S(u, v) rounded to float, its error bound that rounding and the
 * evaluation's. It is slow (a Newton solve per crossed cell) and takes no uvs.
 *
 * `uvs` are face-varying: `uv_indices` gives each face corner its uv (as `indices` gives its
 * vertex), so faces meeting at a seam can give a vertex different uvs; without them the uvs
 * are one per cage vertex. An OBJ cage's are its vt, where its faces' corners name them.
 * `uv_interpolation` is OpenSubdiv's face-varying linear
 * interpolation, from "none" (smooth everywhere, seams included) to "all" (linear: bilinear on
 * each quad, the default, OpenSubdiv's too). "embree" interpolates them with Embree's matching
 * subdivision mode on a second, face-varying topology (rtcInterpolate at the hit):
 * "corners_only", "boundaries" and "all" (Embree has nothing that matches the other three).
 * "osd" refines them with the surface (PrimvarRefiner::InterpolateFaceVarying, then
 * LimitFaceVarying) onto the triangles, split at seams ("uniform" only). Without uvs a
 * hit's uv is its cage face's (u, v).
 */
#include "subdiv/adaptive_mesh.h"
#include "subdiv/cage_check.h"
#include "subdiv/limit_intersector.h"
#include "subdiv/limit_surface.h"
#include "subdiv/obj_cage.h"
#include "subdiv/osd_refiner.h"
#include "subdiv/uniform_refinement.h"

#include <glint/glint.h>

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

using glint::FileLoc;
using glint::SubdivisionCage;
using glint::Vec3f;
namespace subdiv = glint::shapes::subdiv;

// Embree's subdivision faces have at most 15 corners; OpenSubdiv takes any.
constexpr uint32_t kEmbreeMaxFaceSize = 15;
// Each level multiplies the faces by four: level 8 makes 65536 quads of every cage face, past
// which a cage would not fit in memory anyway.
constexpr int kMaxLevel = 8;
// OpenSubdiv isolates features at most this deep.
constexpr int kLimitIsolation = 10;
// "auto" measures curvature on patches isolated this deep: the patches about an extraordinary
// vertex then span an eighth of its faces, whose curvature there is what the dicing meets.
constexpr int kCurvatureIsolation = 3;
// Held per patch: the patch record (some 80 bytes), its start dicing (81 points in double,
// 1944) and OpenSubdiv's table entry (its 16 to 20 control point indices and parameters, 100).
constexpr uint64_t kBytesPerLimitPatch = 80 + 1944 + 100;
// A mesh vertex (position and normal, 24 bytes, plus the welder's 40) per patch grid point, two
// triangles (24) per cell.
constexpr uint64_t kBytesPerPatchCell = 24 + 40 + 24;

// Face-varying uvs add, per quad of the last level, their values at every level (8 bytes a
// level, 11 over all levels as each has a quarter of the next's), their limit (8), and at
// worst (a seam along every edge) three more mesh vertices split off at its corners (32 each).
constexpr uint64_t kUvBytesPerRefinedQuad = 11 + 8 + 3 * 32;
// What refining to the limit holds per quad of the last level, in bytes: Glint's arrays (every
// level's points, 16; the limit points and tangents, 36; the mesh's positions, normals and uvs,
// 32; the normals' sums, 12; two triangles' indices, 24) and OpenSubdiv's topology tables (its
// face, edge and vertex relations, some 150 bytes a quad at each level, 200 over all levels).
constexpr uint64_t kBytesPerRefinedQuad = 16 + 36 + 32 + 12 + 24 + 200;

// Catmull-Clark makes an n-gon n quads at level 1, and every quad four at each level after.
uint64_t refinedQuads(const SubdivisionCage& cage, int level) {
    const uint64_t growth = uint64_t(1) << (2 * (level - 1));
    uint64_t quads = 0;
    for (uint32_t n : cage.faceSizes) quads = glint::addBytes(quads, glint::bytesFor(n, growth));
    return quads;
}

std::vector<uint32_t> indicesFrom(const glint::ParamDict& params, const char* name) {
    std::vector<uint32_t> out;
    for (int i : params.getInts(name)) {
        if (i < 0) params.error(name, "index " + std::to_string(i) + " is negative");
        out.push_back(uint32_t(i));
    }
    return out;
}

// One sharpness per feature, or one given for all of them.
std::vector<float> sharpnessFrom(const glint::ParamDict& params, const char* name, size_t count) {
    std::vector<float> s = params.getFloats(name);
    if (s.size() == 1 && count > 1) s.assign(count, s[0]);
    return s;
}

SubdivisionCage::UvInterpolation uvInterpolationFrom(const glint::ParamDict& params, bool embree) {
    using Uv = SubdivisionCage::UvInterpolation;
    const std::string m = params.getString("uv_interpolation");
    const std::pair<const char*, Uv> modes[] = {{"none", Uv::None},
                                                {"corners_only", Uv::CornersOnly},
                                                {"corners_plus1", Uv::CornersPlus1},
                                                {"corners_plus2", Uv::CornersPlus2},
                                                {"boundaries", Uv::Boundaries},
                                                {"all", Uv::All}};
    for (const auto& [name, mode] : modes) {
        if (m != name) continue;
        // Embree's modes match OpenSubdiv's in these three only (SMOOTH_BOUNDARY, the nearest
        // to "none", differs from it near seams).
        if (embree && mode != Uv::CornersOnly && mode != Uv::Boundaries && mode != Uv::All)
            params.error("uv_interpolation",
                         "\"" + m +
                             "\" has no match in Embree's subdivision modes: use \"method\": "
                             "\"osd\", or \"corners_only\", \"boundaries\" or \"all\"");
        return mode;
    }
    params.error("uv_interpolation",
                 "must be \"none\", \"corners_only\", \"corners_plus1\", \"corners_plus2\", "
                 "\"boundaries\" or \"all\", not \"" +
                     m + "\"");
}

// Face-varying uvs: (u, v) pairs, indexed per face corner by `uv_indices`, or without them
// one per cage vertex (the cage's own indices pick them).
void readUvs(const glint::ParamDict& params, SubdivisionCage* cage) {
    std::vector<float> flat = params.getFloats("uvs");
    if (!cage->uvs.empty()) {
        // From the cage file's vt statements.
        for (const char* key : {"uvs", "uv_indices"})
            if (params.given(key)) params.error(key, "the cage file gives its uvs already");
        return;
    }
    if (flat.size() % 2 != 0)
        params.error("uvs", "needs (u, v) pairs, got " + std::to_string(flat.size()) + " numbers");
    for (size_t i = 0; i + 1 < flat.size(); i += 2) cage->uvs.push_back({flat[i], flat[i + 1]});
    cage->uvIndices = indicesFrom(params, "uv_indices");
    if (!cage->uvs.empty() && !params.given("uv_indices")) {
        if (cage->uvs.size() != cage->positions.size())
            params.error("uvs", "without \"uv_indices\" needs one (u, v) pair per cage vertex (" +
                                    std::to_string(cage->positions.size()) + "), got " +
                                    std::to_string(cage->uvs.size()));
        cage->uvIndices = cage->indices;
    }
    if (cage->uvs.empty() && params.given("uv_interpolation"))
        params.error("uv_interpolation", "applies to \"uvs\", and none are given");
}

SubdivisionCage::Boundary boundaryFrom(const glint::ParamDict& params) {
    std::string b = params.getString("boundary");
    if (b == "none") return SubdivisionCage::Boundary::None;
    if (b == "edge_only") return SubdivisionCage::Boundary::EdgeOnly;
    if (b != "edge_and_corner")
        params.error("boundary",
                     "must be \"none\", \"edge_only\" or \"edge_and_corner\", not \"" + b + "\"");
    return SubdivisionCage::Boundary::EdgeAndCorner;
}

class Subdiv final : public glint::Shape {
  public:
    // Embree's native subdivision of `cage`, or for "auto" its `refinement` where the host
    // finds that cheaper.
    explicit Subdiv(std::shared_ptr<const SubdivisionCage> cage,
                    std::unique_ptr<const subdiv::UniformRefinement> refinement = nullptr)
        : cage_(std::move(cage)), refinement_(std::move(refinement)) {
        for (const Vec3f& p : cage_->positions) bounds_.extend(p);
    }
    // OpenSubdiv's refinement, as triangles.
    explicit Subdiv(std::shared_ptr<const glint::TriangleMesh> mesh) : mesh_(std::move(mesh)) {
        for (const Vec3f& p : mesh_->positions) bounds_.extend(p);
    }
    // The limit surface, intersected by the shape itself.
    explicit Subdiv(std::unique_ptr<const subdiv::LimitIntersector> limit)
        : limit_(std::move(limit)) {
        for (uint32_t i = 0; i < limit_->primitiveCount(); ++i) bounds_.extend(limit_->bounds(i));
    }

    static glint::Object* create(const glint::ParamDict& params, const FileLoc& loc) {
        std::string file = params.getPath("file");
        std::string method = params.getString("method");
        if (method != "embree" && method != "osd" && method != "limit" && method != "auto")
            params.error("method", "must be \"embree\", \"osd\", \"auto\" or \"limit\", not \"" +
                                       method + "\"");
        // "auto" is Embree's subdivision at rates it chooses.
        bool embree = method == "embree" || method == "auto";
        const float maxPixelError = params.getFloat("max_pixel_error");
        if (method != "auto" && params.given("max_pixel_error"))
            params.error("max_pixel_error", "applies to \"method\": \"auto\"");
        if (!(maxPixelError > 0 && std::isfinite(maxPixelError)))
            params.error("max_pixel_error", "must be a positive number of pixels");
        // Each method's own parameter is an error with the others, rather than silently unused.
        float rate = params.getFloat("rate");
        float pixelsPerSegment = params.getFloat("pixels_per_segment");
        int level = params.getInt("level");
        const std::string refinement = params.getString("refinement");
        const int patchSegments = params.getInt("patch_segments");
        if (method != "osd")
            for (const char* osdOnly : {"level", "refinement", "patch_segments"})
                if (params.given(osdOnly)) params.error(osdOnly, "applies to \"method\": \"osd\"");
        if (method != "embree")
            for (const char* embreeOnly : {"rate", "pixels_per_segment"})
                if (params.given(embreeOnly))
                    params.error(embreeOnly, "applies to \"method\": \"embree\"");
        if (refinement != "uniform" && refinement != "adaptive")
            params.error("refinement",
                         "must be \"uniform\" or \"adaptive\", not \"" + refinement + "\"");
        const bool adaptive = refinement == "adaptive";
        if (!adaptive && params.given("patch_segments"))
            params.error("patch_segments", "applies to \"refinement\": \"adaptive\"");
        if (patchSegments < 1 || patchSegments > 64)
            params.error("patch_segments", "must be 1 to 64 segments per patch side");
        if (params.given("rate") && params.given("pixels_per_segment"))
            params.error("pixels_per_segment", "give either \"rate\" or \"pixels_per_segment\"");
        if (params.given("pixels_per_segment") &&
            !(pixelsPerSegment > 0 && std::isfinite(pixelsPerSegment)))
            params.error("pixels_per_segment", "must be a positive number of pixels");
        if (!(rate >= 1 && rate <= 4096))
            params.error("rate", "must be 1 to 4096 segments per edge (Embree's limit)");
        if (level < 1 || level > kMaxLevel)
            params.error("level", "must be 1 to " + std::to_string(kMaxLevel));

        auto cage = std::make_shared<SubdivisionCage>();
        subdiv::CageLocations where;
        std::vector<Vec3f> positions = params.getVec3s("positions");
        std::vector<uint32_t> faceSizes = indicesFrom(params, "face_sizes");
        std::vector<uint32_t> indices = indicesFrom(params, "indices");
        if (!file.empty()) {
            for (const char* inline_ : {"positions", "face_sizes", "indices"})
                if (params.given(inline_))
                    params.error(inline_, "give either \"file\" or inline arrays, not both");
            subdiv::readObjCage(file, params.loc("file"), cage.get(), &where);
        } else {
            if (positions.empty()) glint::throwError(loc, "subdiv needs \"file\" or \"positions\"");
            if (indices.empty()) params.error("indices", "the cage needs faces");
            if (faceSizes.empty()) {
                if (indices.size() % 4 != 0)
                    params.error("indices",
                                 "without \"face_sizes\" every face is a quad: needs "
                                 "four indices per face, got " +
                                     std::to_string(indices.size()));
                faceSizes.assign(indices.size() / 4, 4);
            }
            cage->positions = std::move(positions);
            cage->faceSizes = std::move(faceSizes);
            cage->indices = std::move(indices);
            where.positions = params.loc("positions");
            where.indices = params.loc("indices");
        }
        where.faceSizes = params.loc("face_sizes");
        cage->creaseEdges = indicesFrom(params, "creases");
        cage->creaseSharpness =
            sharpnessFrom(params, "crease_sharpness", cage->creaseEdges.size() / 2);
        cage->cornerVertices = indicesFrom(params, "corners");
        cage->cornerSharpness =
            sharpnessFrom(params, "corner_sharpness", cage->cornerVertices.size());
        cage->holes = indicesFrom(params, "holes");
        cage->boundary = boundaryFrom(params);
        cage->uvInterpolation = uvInterpolationFrom(params, embree);
        const bool uvsFromFile = !cage->uvs.empty();
        readUvs(params, cage.get());
        if (!cage->uvs.empty() && (method == "limit" || adaptive))
            params.error(uvsFromFile ? "file" : "uvs",
                         "uvs need \"method\": \"embree\" or \"osd\" with uniform refinement");
        where.uvs = uvsFromFile ? params.loc("file") : params.loc("uvs");
        where.uvIndices = uvsFromFile ? params.loc("file") : params.loc("uv_indices");
        cage->segmentsPerEdge = rate;
        cage->pixelsPerSegment = params.given("pixels_per_segment") ? pixelsPerSegment : 0;
        where.creases = params.loc("creases");
        where.creaseSharpness = params.loc("crease_sharpness");
        where.corners = params.loc("corners");
        where.cornerSharpness = params.loc("corner_sharpness");
        where.holes = params.loc("holes");
        subdiv::checkCage(*cage, where, embree ? kEmbreeMaxFaceSize : UINT32_MAX);
        const FileLoc& where_ = file.empty() ? loc : params.loc("file");
        const uint64_t uvBytes = cage->uvs.empty() ? 0 : kUvBytesPerRefinedQuad;
        if (method == "auto") {
            cage->maxPixelError = maxPixelError;
            cage->edgeCurvature = subdiv::edgeCurvatures(
                *cage, subdiv::LimitSurface(*cage, kCurvatureIsolation, where_));
            // The host may take OpenSubdiv's uniform refinement instead, up to the deepest
            // level the memory budget holds.
            int deepest = 0;
            while (deepest < kMaxLevel && refinementFits(*cage, deepest + 1, uvBytes)) ++deepest;
            if (deepest == 0)
                return new Subdiv(std::shared_ptr<const SubdivisionCage>(std::move(cage)));
            std::shared_ptr<SubdivisionCage> shared = std::move(cage);
            auto uniform =
                std::make_unique<const subdiv::UniformRefinement>(shared, deepest, where_);
            shared->refinement = uniform.get();
            return new Subdiv(std::shared_ptr<const SubdivisionCage>(std::move(shared)),
                              std::move(uniform));
        }
        if (embree) return new Subdiv(std::shared_ptr<const SubdivisionCage>(std::move(cage)));
        if (method == "limit" || adaptive) {
            // Refining adaptively holds less than uniformly at the same level.
            const int isolation = adaptive ? level : kLimitIsolation;
            if (adaptive) checkRefinementBudget(params, *cage, level, 0);
            auto surface = std::make_unique<const subdiv::LimitSurface>(*cage, isolation, where_);
            const uint64_t patches = surface->patchCount();
            const uint64_t perPatch =
                adaptive ? glint::bytesFor(uint64_t(patchSegments) * uint64_t(patchSegments),
                                           kBytesPerPatchCell)
                         : kBytesPerLimitPatch;
            const std::string refused = glint::memoryBudgetExceeded(
                glint::bytesFor(patches, perPatch),
                std::to_string(patches) + " limit-surface patches of a " +
                    std::to_string(cage->faceSizes.size()) + "-face cage");
            if (!refused.empty()) params.error(adaptive ? "level" : "method", refused);
            if (adaptive)
                return new Subdiv(std::make_shared<const glint::TriangleMesh>(
                    subdiv::tessellatePatches(*surface, patchSegments)));
            return new Subdiv(std::make_unique<const subdiv::LimitIntersector>(std::move(surface)));
        }
        checkRefinementBudget(params, *cage, level, uvBytes);
        return new Subdiv(std::make_shared<const glint::TriangleMesh>(
            subdiv::refineToLimit(*cage, level, where_)));
    }

    static bool refinementFits(const SubdivisionCage& cage, int level, uint64_t extraPerQuad) {
        return glint::memoryBudgetExceeded(
                   glint::bytesFor(refinedQuads(cage, level), kBytesPerRefinedQuad + extraPerQuad),
                   "")
            .empty();
    }
    static void checkRefinementBudget(const glint::ParamDict& params, const SubdivisionCage& cage,
                                      int level, uint64_t extraPerQuad) {
        const uint64_t quads = refinedQuads(cage, level);
        const std::string refused = glint::memoryBudgetExceeded(
            glint::bytesFor(quads, kBytesPerRefinedQuad + extraPerQuad),
            "level " + std::to_string(level) + " of a " + std::to_string(cage.faceSizes.size()) +
                "-face cage (" + std::to_string(quads) + " quads)");
        if (!refused.empty()) params.error("level", refused);
    }
    glint::NativeGeometry nativeGeometry() const override {
        if (mesh_) return glint::NativeGeometry::triangles(mesh_.get());
        if (limit_) return {};
        return glint::NativeGeometry::subdivision(cage_.get());
    }
    uint32_t primitiveCount() const override { return limit_ ? limit_->primitiveCount() : 1; }
    // Catmull-Clark's weights are positive and sum to one (creases and corners included), so
    // the limit surface lies in the cage's convex hull, and inside its box; a limit patch lies
    // in its control hull.
    glint::Bounds3f bounds(uint32_t prim) const override {
        return limit_ ? limit_->bounds(prim) : bounds_;
    }
    bool intersect(uint32_t prim, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        return limit_->intersect(prim, ray, tMin, tMax, hit);
    }

  private:
    std::shared_ptr<const SubdivisionCage> cage_;
    // "auto": the cage's `refinement` points at it.
    std::unique_ptr<const subdiv::UniformRefinement> refinement_;
    std::shared_ptr<const glint::TriangleMesh> mesh_;
    std::unique_ptr<const subdiv::LimitIntersector> limit_;
    glint::Bounds3f bounds_;
};

constexpr glint::ParamSpec kParams[] = {
    {"file", glint::ParamType::Path, "\"\"", "Wavefront OBJ cage"},
    {"positions", glint::ParamType::Vec3Array, "[]", "inline cage vertices"},
    {"face_sizes", glint::ParamType::IntArray, "[]", "corners of each face (empty: quads)"},
    {"indices", glint::ParamType::IntArray, "[]", "the faces' vertex indices"},
    {"creases", glint::ParamType::IntArray, "[]", "vertex pairs of sharpened edges"},
    {"crease_sharpness", glint::ParamType::FloatArray, "[]", "per crease, or one for all"},
    {"corners", glint::ParamType::IntArray, "[]", "sharpened vertices"},
    {"corner_sharpness", glint::ParamType::FloatArray, "[]", "per corner, or one for all"},
    {"holes", glint::ParamType::IntArray, "[]", "faces left out"},
    {"boundary", glint::ParamType::String, "\"edge_and_corner\"",
     "\"none\", \"edge_only\" or \"edge_and_corner\""},
    {"uvs", glint::ParamType::FloatArray, "[]", "(u, v) pairs"},
    {"uv_indices", glint::ParamType::IntArray, "[]", "per face corner (empty: per vertex)"},
    {"uv_interpolation", glint::ParamType::String, "\"all\"",
     "OpenSubdiv's face-varying linear interpolation"},
    {"method", glint::ParamType::String, "\"embree\"",
     "\"embree\", \"osd\", \"auto\" or \"limit\""},
    {"rate", glint::ParamType::Float, "8", "embree: segments per edge"},
    {"pixels_per_segment", glint::ParamType::Float, "0", "embree: rate from size on screen"},
    {"level", glint::ParamType::Int, "3", "osd: refinement level"},
    {"refinement", glint::ParamType::String, "\"uniform\"", "osd: \"uniform\" or \"adaptive\""},
    {"patch_segments", glint::ParamType::Int, "1", "osd adaptive: segments per patch side"},
    {"max_pixel_error", glint::ParamType::Float, "0.5", "auto: largest pixel error"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "subdiv",
             "Catmull-Clark subdivision surface (Embree native or OpenSubdiv)", kParams,
             Subdiv::create)
