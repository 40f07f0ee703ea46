// SPDX-License-Identifier: Apache-2.0
// OpenSubdiv's limit surface of a cage: the feature-adaptive patch table (Far::PatchTable) with
// its control points in double, evaluated per patch. Regular faces are exact bicubic B-spline
// patches; faces around extraordinary vertices are isolated to a depth and closed by Gregory
// patches; infinitely sharp creases and corners are exact patches of their own.
#pragma once

#include <glint/shape.h>

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <memory>
#include <vector>

namespace glint::shapes::subdiv {

class LimitSurface {
  public:
    /// A patch's domain in its ptex face: [u0, u0 + size] x [v0, v0 + size].
    struct Patch {
        OpenSubdiv::Far::PatchTable::PatchHandle handle;
        int ptexFace = 0;
        double u0 = 0, v0 = 0, size = 1;
        /// Refinement depth, and the edges (bit 0: v = v0, 1: u = u0 + size, 2: v = v0 + size,
        /// 3: u = u0) that a patch one level deeper shares, half of it each side.
        int depth = 0;
        unsigned transition = 0;
        /// The edges (bits as `transition`) on the surface's boundary or an infinitely sharp
        /// crease, where the patch on the other side (if any) has a normal of its own.
        unsigned boundary = 0;
        /// A patch of a face that is not a quad (whose ptex faces are its quarters).
        bool nonQuad = false;
        /// A bicubic B-spline patch; else a Gregory patch closing an extraordinary vertex, whose
        /// derivatives OpenSubdiv gives to about 1% (SubdivLimit.DerivativesAre...).
        bool regular = true;
        /// A box holding the patch: its control hull's (B-spline and Gregory patches lie in
        /// the convex hull of their control points; boundary patches' implied phantom points
        /// included).
        Vec3d lower, upper;
    };
    /// Position and derivatives in the ptex face's (u, v), and sum |w_i| |c_i| over the patch's
    /// weights and control points (what the evaluation's rounding error is relative to).
    struct Eval {
        Vec3d p, du, dv, duu, duv, dvv;
        double magnitude = 0;
    };

    /// Isolates features to `isolation` (1 to 10, OpenSubdiv's limit). The cage has been
    /// checked; OpenSubdiv refusing it is an error at `loc`.
    LimitSurface(const SubdivisionCage& cage, int isolation, const FileLoc& loc);
    ~LimitSurface();
    LimitSurface(const LimitSurface&) = delete;
    LimitSurface& operator=(const LimitSurface&) = delete;

    size_t patchCount() const { return patches_.size(); }
    const Patch& patch(size_t i) const { return patches_[i]; }
    /// At (u, v) of patch i's ptex face (inside its domain).
    Eval evaluate(size_t i, double u, double v) const;
    /// At (u, v) of a ptex face (a quad of the cage, or a quarter of an n-gon's), through the
    /// patch that covers it; false where none does (a hole).
    bool at(int ptexFace, double u, double v, Eval* out) const;
    /// Bound on the rounding error of evaluate()'s position, per axis, for an Eval's magnitude:
    /// the weighted sum of at most 20 points, after a basis evaluation of some 60 operations,
    /// from control points refined through `isolation` levels of weighted sums.
    double errorBound(double magnitude) const { return gammaD(roundingSteps_) * magnitude; }

  private:
    std::unique_ptr<OpenSubdiv::Far::TopologyRefiner> refiner_;
    std::unique_ptr<OpenSubdiv::Far::PatchTable> table_;
    std::unique_ptr<OpenSubdiv::Far::PatchMap> map_;
    std::vector<Vec3d> points_;
    std::vector<Patch> patches_;
    int roundingSteps_ = 0;
};

/// The larger of the principal curvatures' magnitudes at an evaluation (from the first and
/// second fundamental forms); 0 where the tangents are degenerate.
double largestCurvature(const LimitSurface::Eval& e);

/// Per entry of `cage.indices`, the largest principal curvature sampled inside the patches of
/// the faces on either side of the edge from that corner to the next (4 x 4 points a patch,
/// away from its corners, where an extraordinary vertex's curvature is unbounded): the same
/// for both faces of an edge.
std::vector<float> edgeCurvatures(const SubdivisionCage& cage, const LimitSurface& surface);

}  // namespace glint::shapes::subdiv
