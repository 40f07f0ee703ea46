// SPDX-License-Identifier: Apache-2.0
// A shape placed in an enclosing space by an affine transform, and the mapping of rays in and of
// hits out that every such placement needs: a CSG operand in its parent's object space, an
// analytic shape in render space. Shapes intersect in their own (child) space, so the ray goes in
// with its direction unnormalised (t then means the same in both spaces) and the hit comes out
// with its error bound propagated, its normals transformed and renormalised, and its radius of
// curvature scaled conservatively.
#pragma once

#include <glint/math.h>
#include <glint/shape.h>

#include <algorithm>
#include <cmath>

namespace glint {

class Placement {
  public:
    /// The identity placement: every mapping returns its argument.
    Placement() = default;
    explicit Placement(const Transform& parentFromChild)
        : parentFromChild_(parentFromChild),
          childFromParent_(parentFromChild.inverse()),
          identity_(parentFromChild.isIdentity()),
          curvatureScale_(curvatureRadiusScale(parentFromChild)) {}

    const Transform& parentFromChild() const { return parentFromChild_; }
    const Transform& childFromParent() const { return childFromParent_; }
    /// True when the child's space is the parent's: the mappings then copy, with no rounding.
    bool identity() const { return identity_; }
    /// curvatureRadiusScale(parentFromChild()): how the placement scales radii of curvature.
    float curvatureScale() const { return curvatureScale_; }

    /// The ray in child space. The direction is not renormalised, so t means the same in both.
    Ray toChild(const Ray& ray) const {
        if (identity_) return ray;
        return {childFromParent_.point(ray.o), childFromParent_.vector(ray.d)};
    }
    /// A point in child space, in double: for exact classification (Shape::inside), which must
    /// see the point before any rounding to float.
    Vec3d toChild(const Vec3d& p) const { return identity_ ? p : childFromParent_.point(p); }
    /// Bound on the rounding toChild(ray) adds to the ray's origin (zero for the identity):
    /// the child-space origin is within this of the exact image of the parent-space one.
    Vec3f childOriginError(const Ray& ray) const {
        Vec3f error{0, 0, 0};
        if (!identity_) childFromParent_.point(ray.o, Vec3f{0, 0, 0}, &error);
        return error;
    }

    /// A child-space hit in parent space: the point with its error bound carried through
    /// Transform::point, both normals transformed as normals and renormalised, and the radius of
    /// curvature scaled by curvatureScale() (a lower bound, as ShapeHit::curvatureRadius must
    /// be). t, uv and the rest are unchanged.
    ShapeHit toParent(const ShapeHit& childHit) const {
        ShapeHit hit = childHit;
        if (identity_) return hit;
        hit.p = parentFromChild_.point(childHit.p, childHit.pError, &hit.pError);
        hit.ng = normalize(parentFromChild_.normal(childHit.ng));
        hit.ns = normalize(parentFromChild_.normal(childHit.ns));
        hit.dpdu = parentFromChild_.vector(childHit.dpdu);
        hit.dpdv = parentFromChild_.vector(childHit.dpdv);
        hit.curvatureRadius = childHit.curvatureRadius * curvatureScale_;
        return hit;
    }

    /// Child-space bounds in parent space, padded so that they still contain every hit point
    /// toParent(hit) reports and its error box: the rounding Transform::point(p, pError, ...)
    /// adds is (gammaD(4) + eps) of the magnitude sum plus half an ulp of the result, both within
    /// gamma(3) of the magnitude sum (which is at least the result's magnitude). The mapped error
    /// boxes themselves are inside the mapped bounds, since the child's bounds contain them.
    Bounds3f toParent(const Bounds3f& childBounds) const {
        const Bounds3f& b = childBounds;
        if (identity_ || b.empty()) return b;
        Bounds3f r = parentFromChild_.bounds(b);
        const auto& m = parentFromChild_.matrix().m;
        for (int i = 0; i < 3; ++i) {
            double magnitude = std::abs(m[i][3]);
            for (int j = 0; j < 3; ++j)
                magnitude += std::abs(m[i][j]) *
                             double(std::max(std::abs(b.lower[j]), std::abs(b.upper[j])));
            float pad = nextFloatUp(gamma(3) * float(magnitude));
            r.lower[i] = nextFloatDown(r.lower[i] - pad);
            r.upper[i] = nextFloatUp(r.upper[i] + pad);
        }
        return r;
    }

  private:
    Transform parentFromChild_, childFromParent_;
    bool identity_ = true;
    float curvatureScale_ = 1;
};

}  // namespace glint
