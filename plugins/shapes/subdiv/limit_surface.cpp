// SPDX-License-Identifier: Apache-2.0
#include "limit_surface.h"

#include "osd_refiner.h"

#include <opensubdiv/far/patchTableFactory.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace glint::shapes::subdiv {

namespace {

using namespace OpenSubdiv;

// The primvar type PrimvarRefinerReal<double> and the local-point stencils take.
struct PointD {
    Vec3d v;
    void Clear(void* = nullptr) { v = {}; }
    void AddWithWeight(const PointD& s, double w) { v += s.v * w; }
};

// Gregory patches have the most control points.
constexpr int kMaxPatchPoints = 20;

void extend(Vec3d* lower, Vec3d* upper, const Vec3d& p) {
    *lower = min(*lower, p);
    *upper = max(*upper, p);
}

}  // namespace

LimitSurface::LimitSurface(const SubdivisionCage& cage, int isolation, const FileLoc& loc)
    : refiner_(makeRefiner(cage)) {
    if (!refiner_) throwError(loc, "OpenSubdiv could not build the cage's topology");
    Far::PatchTableFactory::Options options{unsigned(isolation)};
    // Infinitely sharp creases and corners as exact patches, rather than isolated towards them.
    options.useInfSharpPatch = true;
    options.SetPatchPrecision<double>();
    options.SetEndCapType(Far::PatchTableFactory::Options::ENDCAP_GREGORY_BASIS);
    refiner_->RefineAdaptive(options.GetRefineAdaptiveOptions());
    table_.reset(Far::PatchTableFactory::Create(*refiner_, options));
    if (!table_ || table_->GetNumPatchesTotal() == 0)
        throwError(loc, "the cage has no faces to make patches of (every face a hole?)");

    const int refined = refiner_->GetNumVerticesTotal();
    std::vector<PointD> points(size_t(refined) + size_t(table_->GetNumLocalPoints()));
    for (size_t i = 0; i < cage.positions.size(); ++i) points[i].v = Vec3d(cage.positions[i]);
    Far::PrimvarRefinerReal<double> primvar(*refiner_);
    PointD* src = points.data();
    for (int l = 1; l < refiner_->GetNumLevels(); ++l) {
        PointD* dst = src + refiner_->GetLevel(l - 1).GetNumVertices();
        primvar.Interpolate(l, src, dst);
        src = dst;
    }
    // The Gregory patches' own points, from the table's double-precision stencils
    // (ComputeLocalPointValues takes only float ones).
    if (const Far::StencilTableReal<double>* local = table_->GetLocalPointStencilTable<double>())
        local->UpdateValues(points.data(), points.data() + refined);
    points_.reserve(points.size());
    for (const PointD& p : points) points_.push_back(p.v);
    map_ = std::make_unique<Far::PatchMap>(*table_);
    // Each level's points are weighted sums of the last's (a few dozen operations at most), then
    // the basis (some 60 operations) and the sum over at most 20 control points.
    roundingSteps_ = 80 + 30 * (refiner_->GetNumLevels() - 1);

    int absolute = 0;
    for (int a = 0; a < table_->GetNumPatchArrays(); ++a) {
        const Far::PatchDescriptor desc = table_->GetPatchArrayDescriptor(a);
        const int cvs = desc.GetNumControlVertices();
        const bool regular = desc.GetType() == Far::PatchDescriptor::REGULAR;
        if (!regular && desc.GetType() != Far::PatchDescriptor::GREGORY_BASIS)
            throwError(loc, "OpenSubdiv made a patch type the limit surface does not handle");
        for (int j = 0; j < table_->GetNumPatches(a); ++j, ++absolute) {
            Patch patch;
            patch.handle.arrayIndex = a;
            patch.handle.patchIndex = absolute;
            patch.handle.vertIndex = j * cvs;
            const Far::PatchParam param = table_->GetPatchParam(a, j);
            patch.ptexFace = param.GetFaceId();
            patch.size = double(param.GetParamFraction());
            patch.u0 = param.GetU() * patch.size;
            patch.v0 = param.GetV() * patch.size;
            patch.depth = param.GetDepth();
            patch.transition = param.GetTransition();
            patch.boundary = regular ? param.GetBoundary() : 0;
            patch.nonQuad = param.NonQuadRoot();
            patch.regular = regular;
            Far::ConstIndexArray idx = table_->GetPatchVertices(patch.handle);
            constexpr double kInf = std::numeric_limits<double>::infinity();
            patch.lower = {kInf, kInf, kInf};
            patch.upper = -patch.lower;
            for (int k = 0; k < cvs; ++k)
                extend(&patch.lower, &patch.upper, points_[size_t(idx[k])]);
            if (regular && param.GetBoundary() != 0) {
                // OpenSubdiv folds a boundary's phantom row into the two rows inside it
                // (phantom = 2 a - b), so the patch is the B-spline of those phantoms: box them
                // too, for every side and corner that may be one.
                auto at = [&](int row, int col) { return points_[size_t(idx[4 * row + col])]; };
                for (int i = 0; i < 4; ++i) {
                    extend(&patch.lower, &patch.upper, at(1, i) * 2.0 - at(2, i));
                    extend(&patch.lower, &patch.upper, at(2, i) * 2.0 - at(1, i));
                    extend(&patch.lower, &patch.upper, at(i, 1) * 2.0 - at(i, 2));
                    extend(&patch.lower, &patch.upper, at(i, 2) * 2.0 - at(i, 1));
                }
                for (int r : {1, 2})
                    for (int c : {1, 2}) {
                        const int r2 = 3 - r, c2 = 3 - c;
                        Vec3d rowOut = at(r, c) * 2.0 - at(r2, c);
                        Vec3d rowOut2 = at(r, c2) * 2.0 - at(r2, c2);
                        extend(&patch.lower, &patch.upper, rowOut * 2.0 - rowOut2);
                    }
            }
            patches_.push_back(patch);
        }
    }
}

LimitSurface::~LimitSurface() = default;

LimitSurface::Eval LimitSurface::evaluate(size_t i, double u, double v) const {
    const Patch& patch = patches_[i];
    double w[6][kMaxPatchPoints];
    table_->EvaluateBasis(patch.handle, u, v, w[0], w[1], w[2], w[3], w[4], w[5]);
    Far::ConstIndexArray idx = table_->GetPatchVertices(patch.handle);
    Vec3d out[6];
    double magnitude = 0;
    for (int k = 0; k < idx.size(); ++k) {
        const Vec3d& c = points_[size_t(idx[k])];
        for (int d = 0; d < 6; ++d) out[d] += c * w[d][k];
        magnitude += std::abs(w[0][k]) * maxComponent(abs(c));
    }
    // OpenSubdiv scales the derivatives of a non-quad face's patches by 2^depth, as if the
    // ptex face were the whole face; it is a quarter, one level less (finite differences of
    // the position say so): halve them, and quarter the second ones.
    if (patch.nonQuad) {
        out[1] = out[1] * 0.5, out[2] = out[2] * 0.5;
        out[3] = out[3] * 0.25, out[4] = out[4] * 0.25, out[5] = out[5] * 0.25;
    }
    return {out[0], out[1], out[2], out[3], out[4], out[5], magnitude};
}

bool LimitSurface::at(int ptexFace, double u, double v, Eval* out) const {
    const Far::PatchTable::PatchHandle* h = map_->FindPatch(ptexFace, u, v);
    if (!h) return false;
    *out = evaluate(size_t(h->patchIndex), u, v);
    return true;
}

double largestCurvature(const LimitSurface::Eval& e) {
    Vec3d n = cross(e.du, e.dv);
    const double len = length(n);
    const double E = dot(e.du, e.du), F = dot(e.du, e.dv), G = dot(e.dv, e.dv);
    const double area = E * G - F * F;
    if (!(len > 0) || !(area > 0)) return 0;
    n = n / len;
    const double L = dot(e.duu, n), M = dot(e.duv, n), N = dot(e.dvv, n);
    const double K = (L * N - M * M) / area, H = (E * N - 2 * F * M + G * L) / (2 * area);
    return std::abs(H) + std::sqrt(std::max(0.0, H * H - K));
}

std::vector<float> edgeCurvatures(const SubdivisionCage& cage, const LimitSurface& surface) {
    // Ptex faces in face order: one for a quad, one per corner of any other face.
    std::vector<uint32_t> faceOfPtex;
    for (uint32_t f = 0; f < cage.faceSizes.size(); ++f)
        faceOfPtex.insert(faceOfPtex.end(), cage.faceSizes[f] == 4 ? 1 : cage.faceSizes[f], f);
    std::vector<double> face(cage.faceSizes.size());
    constexpr int kSamples = 4;
    for (size_t i = 0; i < surface.patchCount(); ++i) {
        const LimitSurface::Patch& p = surface.patch(i);
        double& k = face[faceOfPtex[size_t(p.ptexFace)]];
        for (int a = 0; a < kSamples; ++a)
            for (int b = 0; b < kSamples; ++b)
                k = std::max(
                    k, largestCurvature(surface.evaluate(i, p.u0 + p.size * (a + 0.5) / kSamples,
                                                         p.v0 + p.size * (b + 0.5) / kSamples)));
    }
    // Each undirected edge takes the larger of its faces'.
    std::unordered_map<uint64_t, double> edge;
    auto key = [](uint32_t a, uint32_t b) {
        return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
    };
    auto corners = [&](auto&& visit) {
        size_t first = 0;
        for (uint32_t f = 0; f < cage.faceSizes.size(); ++f) {
            const uint32_t n = cage.faceSizes[f];
            for (uint32_t c = 0; c < n; ++c)
                visit(f, first + c,
                      key(cage.indices[first + c], cage.indices[first + (c + 1) % n]));
            first += n;
        }
    };
    corners([&](uint32_t f, size_t, uint64_t e) { edge[e] = std::max(edge[e], face[f]); });
    std::vector<float> out(cage.indices.size());
    corners([&](uint32_t, size_t corner, uint64_t e) {
        out[corner] = float(edge[e]);
        // Rounded up, so that the float is no smaller than what was measured.
        if (double(out[corner]) < edge[e])
            out[corner] = std::nextafter(out[corner], std::numeric_limits<float>::infinity());
    });
    return out;
}

}  // namespace glint::shapes::subdiv
