// SPDX-License-Identifier: Apache-2.0
// A rectangle seen from a point, sampled uniformly in the solid angle it subtends: Urena,
// Fajardo and King, "An Area-Preserving Parametrization for Spherical Rectangles" (EGSR 2013),
// as pbrt-v4's SampleSphericalRectangle follows it, in double. The polygon shape samples an
// emissive rectangle with it.
#pragma once

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace glint::shapes {

/// The spherical rectangle that the rectangle `corner + a ex + b ey` (a, b in [0, 1], ex and ey
/// orthogonal) subtends at a point, in the paper's local frame: x along ex, y along ey, z along
/// their normal turned away from the rectangle, so that the rectangle lies at z = z0 < 0 and
/// spans [x0, x1] x [y0, y1].
class SphericalRectangle {
  public:
    /// Nothing when the point is in the rectangle's plane (it subtends no solid angle).
    static std::optional<SphericalRectangle> seenFrom(const Vec3d& ref, const Vec3d& corner,
                                                      const Vec3d& ex, const Vec3d& ey) {
        SphericalRectangle r;
        double exl = length(ex), eyl = length(ey);
        r.x_ = ex / exl;
        r.y_ = ey / eyl;
        r.z_ = cross(r.x_, r.y_);
        Vec3d d = corner - ref;
        r.z0_ = dot(d, r.z_);
        if (!(r.z0_ != 0)) return std::nullopt;
        if (r.z0_ > 0) {
            r.z_ = -r.z_;
            r.z0_ = -r.z0_;
        }
        r.x0_ = dot(d, r.x_);
        r.y0_ = dot(d, r.y_);
        r.x1_ = r.x0_ + exl;
        r.y1_ = r.y0_ + eyl;
        r.ref_ = ref;
        // The interior angles between the planes through the point and neighbouring edges, by
        // atan2 of the closed forms of those planes' normals' cross and dot products: accurate
        // at every angle, where acos of a normalised dot product is not near 0 and pi.
        const double az = std::abs(r.z0_);
        auto norm = [&](double x, double y) { return std::sqrt(x * x + y * y + r.z0_ * r.z0_); };
        r.g0_ = std::atan2(az * norm(r.x1_, r.y0_), r.y0_ * r.x1_);
        r.g1_ = std::atan2(az * norm(r.x1_, r.y1_), -r.x1_ * r.y1_);
        r.g2_ = std::atan2(az * norm(r.x0_, r.y1_), r.x0_ * r.y1_);
        r.g3_ = std::atan2(az * norm(r.x0_, r.y0_), -r.x0_ * r.y0_);
        r.solidAngle_ = r.g0_ + r.g1_ + r.g2_ + r.g3_ - 2 * kPiD;
        r.b0_ = -r.y0_ / std::sqrt(r.z0_ * r.z0_ + r.y0_ * r.y0_);
        r.b1_ = r.y1_ / std::sqrt(r.z0_ * r.z0_ + r.y1_ * r.y1_);
        if (!(r.solidAngle_ > 0)) return std::nullopt;
        return r;
    }

    /// The solid angle subtended: the sum of the four interior angles less 2 pi.
    double solidAngle() const { return solidAngle_; }

    /// Whether sample() is exact to float precision here. The four angles and the angle the
    /// sample starts from each carry an absolute rounding error below gammaD(8) 4 pi (atan2 and
    /// the sums in double), while the solid angle and the span the first coordinate is drawn
    /// from are both solidAngle() wide: below that error over 2^-24 (float's unit roundoff,
    /// what the sampled point is rounded to anyway), about 1.9e-7 sr, the parametrisation is
    /// coarser than the point it returns. The rectangle is then at least 2300 times further
    /// than it is wide, and area sampling, whose density varies across it by less than that
    /// ratio, is as good.
    bool exact() const { return solidAngle_ * double(kMachineEpsilon) > gammaD(8) * 4 * kPiD; }

    /// The point of the rectangle whose direction is the sample u in [0, 1)^2 of the solid
    /// angle, uniformly distributed over it.
    Vec3d sample(Vec2f u) const {
        // The first coordinate from the area of the spherical rectangle left of it.
        double au = double(u.x) * solidAngle_ - (g2_ + g3_);
        double fu = (std::cos(au) * b0_ - b1_) / std::sin(au);
        double cu = std::copysign(1 / std::sqrt(fu * fu + b0_ * b0_), fu);
        double xu = -(cu * z0_) / std::sqrt(std::max(0.0, 1 - cu * cu));
        if (!(xu >= x0_)) xu = x0_;  // also the cu = +-1 and NaN ends of the parametrisation
        xu = std::min(xu, x1_);
        // The second uniformly in the cosine of the angle along the chosen line.
        double dd = std::sqrt(xu * xu + z0_ * z0_);
        double h0 = y0_ / std::sqrt(dd * dd + y0_ * y0_);
        double h1 = y1_ / std::sqrt(dd * dd + y1_ * y1_);
        double hv = h0 + double(u.y) * (h1 - h0);
        double rest = 1 - hv * hv;
        double yv = rest > 0 ? hv * dd / std::sqrt(rest) : (hv > 0 ? y1_ : y0_);
        yv = std::clamp(yv, y0_, y1_);
        return ref_ + x_ * xu + y_ * yv + z_ * z0_;
    }

  private:
    Vec3d ref_, x_, y_, z_;
    double x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0, z0_ = 0;
    double g0_ = 0, g1_ = 0, g2_ = 0, g3_ = 0, b0_ = 0, b1_ = 0, solidAngle_ = 0;
};

}  // namespace glint::shapes
