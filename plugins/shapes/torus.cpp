// SPDX-License-Identifier: Apache-2.0
/**
 * torus — analytic torus about the y axis (POV-Ray's convention), a closed solid.
 *
 * | parameter    | type   | default  | meaning                                             |
 * |--------------|--------|----------|-----------------------------------------------------|
 * | major_radius | float  | 1        | radius of the tube's centre circle (> 0)            |
 * | minor_radius | float  | 0.25     | radius of the tube (> 0)                            |
 * | method       | string | "robust" | "robust" or "naive" (textbook float Ferrari solver) |
 *
 * The centre circle lies in the xz-plane, centred at the origin. The solid is where the quartic
 * F(p) = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) is negative. For minor < major that is the
 * ring torus. minor >= major is accepted: F factors into ((rho - R)^2 + y^2 - r^2) ((rho + R)^2 +
 * y^2 - r^2) with rho the distance from the y axis, so F < 0 is the spindle's outer "apple" with
 * its self-intersection, the inner "lemon", taken away -- a closed solid whose boundary is both
 * surfaces (minor == major, the horn torus, touches itself only at the origin). Every boundary
 * crossing is reported, with the normal pointing out of that solid (into the lemon on the lemon).
 *
 * "robust" isolates the real roots of the quartic in double precision after moving the ray's
 * origin to its point closest to the centre and scaling the torus into the unit sphere, so it
 * does not miss rays tangent to the inner or outer equator, rays through the hole or along the
 * axis, at any scale; hit points are projected onto the surface. "naive" is the textbook: the
 * quartic's coefficients in float for the raw ray, solved in closed form (Graphics Gems'
 * SolveQuartic), p = o + t d. uv: u = azimuth about +y (from +x towards +z) / 2pi, v = angle
 * around the tube (0 on the outer equator, 1/4 on top) / 2pi.
 */
#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

using glint::Vec3d;
using glint::Vec3f;

// ---- The textbook solver, in float (for "method": "naive") ------------------------------------
// Jochen Schwarze, "Cubic and Quartic Roots", Graphics Gems I (1990), written out again in single
// precision with its own near-zero tests; no attempt is made to make it stable.

constexpr float kEqnEps = 1e-9f;
bool isZero(float x) {
    return x > -kEqnEps && x < kEqnEps;
}

// c[0] + c[1] x + c[2] x^2 = 0
int solveQuadricF(const float c[3], float s[2]) {
    float p = c[1] / (2 * c[2]), q = c[0] / c[2];
    float D = p * p - q;
    if (isZero(D)) {
        s[0] = -p;
        return 1;
    }
    if (D < 0) return 0;
    float sq = std::sqrt(D);
    s[0] = sq - p;
    s[1] = -sq - p;
    return 2;
}

int solveCubicF(const float c[4], float s[3]) {
    float A = c[2] / c[3], B = c[1] / c[3], C = c[0] / c[3];
    float sqA = A * A;
    float p = 1.f / 3 * (-1.f / 3 * sqA + B);
    float q = 1.f / 2 * (2.f / 27 * A * sqA - 1.f / 3 * A * B + C);
    float cbp = p * p * p;
    float D = q * q + cbp;
    int num;
    if (isZero(D)) {
        if (isZero(q)) {
            s[0] = 0;
            num = 1;
        } else {
            float u = std::cbrt(-q);
            s[0] = 2 * u;
            s[1] = -u;
            num = 2;
        }
    } else if (D < 0) {
        float phi = 1.f / 3 * std::acos(-q / std::sqrt(-cbp));
        float t = 2 * std::sqrt(-p);
        s[0] = t * std::cos(phi);
        s[1] = -t * std::cos(phi + glint::kPi / 3);
        s[2] = -t * std::cos(phi - glint::kPi / 3);
        num = 3;
    } else {
        float sq = std::sqrt(D);
        s[0] = std::cbrt(sq - q) - std::cbrt(sq + q);
        num = 1;
    }
    float sub = 1.f / 3 * A;
    for (int i = 0; i < num; ++i) s[i] -= sub;
    return num;
}

int solveQuarticF(const float c[5], float s[4]) {
    float A = c[3] / c[4], B = c[2] / c[4], C = c[1] / c[4], D = c[0] / c[4];
    float sqA = A * A;
    float p = -3.f / 8 * sqA + B;
    float q = 1.f / 8 * sqA * A - 1.f / 2 * A * B + C;
    float r = -3.f / 256 * sqA * sqA + 1.f / 16 * sqA * B - 1.f / 4 * A * C + D;
    int num;
    float coeffs[4];
    if (isZero(r)) {
        coeffs[0] = q;
        coeffs[1] = p;
        coeffs[2] = 0;
        coeffs[3] = 1;
        num = solveCubicF(coeffs, s);
        s[num++] = 0;
    } else {
        coeffs[0] = 1.f / 2 * r * p - 1.f / 8 * q * q;
        coeffs[1] = -r;
        coeffs[2] = -1.f / 2 * p;
        coeffs[3] = 1;
        solveCubicF(coeffs, s);
        float z = s[0];
        float u = z * z - r, v = 2 * z - p;
        if (isZero(u))
            u = 0;
        else if (u > 0)
            u = std::sqrt(u);
        else
            return 0;
        if (isZero(v))
            v = 0;
        else if (v > 0)
            v = std::sqrt(v);
        else
            return 0;
        float q1[3] = {z - u, q < 0 ? -v : v, 1};
        float q2[3] = {z + u, q < 0 ? v : -v, 1};
        num = solveQuadricF(q1, s);
        num += solveQuadricF(q2, s + num);
    }
    float sub = 1.f / 4 * A;
    for (int i = 0; i < num; ++i) s[i] -= sub;
    return num;
}

class Torus final : public glint::Shape {
  public:
    Torus(float major, float minor, glint::IntersectMethod method)
        : majorRadius_(major), minorRadius_(minor), method_(method) {
        // Work in units of L = R + r, the bounding sphere's radius: the problem is then of unit
        // size whatever the torus' size and proportions, so one absolute tolerance serves. The
        // comments below write M = R / L and m = r / L for the radii in those units.
        outerRadius_ = double(majorRadius_) + double(minorRadius_);
        normMajor_ = double(majorRadius_) / outerRadius_;
        normMinor_ = double(minorRadius_) / outerRadius_;
    }

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        float major = params.getFloat("major_radius");
        float minor = params.getFloat("minor_radius");
        glint::IntersectMethod method = params.getMethod();
        // !(x > 0) also rejects NaN; infinite radii have no bounds and no surface.
        if (!(major > 0) || std::isinf(major))
            params.error("major_radius", "must be positive and finite");
        if (!(minor > 0) || std::isinf(minor))
            params.error("minor_radius", "must be positive and finite");
        if (std::isinf(major + minor))
            params.error("minor_radius", "major_radius + minor_radius overflows a float");
        return new Torus(major, minor, method);
    }

    bool isSolid() const override { return true; }

    // F < 0 decided on its factors: F = f1 f2 with f1 = (rho - R)^2 + y^2 - r^2 and
    // f2 = f1 + 4 R rho, so F < 0 exactly when f1 < 0 < f2. The expanded quartic would subtract
    // two terms of size 4 R^4 and leave an error of ~eps R^4, i.e. a distance error of ~eps R^3 / r
    // (relative to the tube, eps (R / r)^2): poor for thin tori. In f1 the only cancellation is
    // rho - R, with rho's rounding error eps rho, so a point is classified correctly unless it is
    // within a few eps_double * (R + r) of the surface, 2^-29 of the spacing of floats there; float
    // points exactly on the surface ((R + r, 0, 0), ...) give f1 == 0 exactly: outside.
    bool inside(const glint::Vec3d& p) const override {
        double x = p.x, y = p.y, z = p.z, R = majorRadius_, r = minorRadius_;
        double rho = std::sqrt(x * x + z * z);
        double f1 = (rho - R) * (rho - R) + y * y - r * r;
        double f2 = (rho + R) * (rho + R) + y * y - r * r;
        return f1 < 0 && f2 > 0;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        // Every hit point lies within gammaD(16) (R + r) of the surface before rounding to float,
        // and its error box adds gamma(1) |p| + gammaD(16) (R + r) (see intersect): gamma(4)
        // (R + r) covers both roundings and the double terms with room to spare.
        double pad = double(glint::gamma(4)) * outerRadius_;
        float xz = glint::nextFloatUp(float(outerRadius_ + pad));
        float y = glint::nextFloatUp(float(double(minorRadius_) + pad));
        glint::Bounds3f b;
        b.extend(Vec3f{-xz, -y, -xz});
        b.extend(Vec3f{xz, y, xz});
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        Solve sv;
        if (!solve(ray, tMin, tMax, &sv)) return false;
        fillHit(sv, hit);
        return true;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        Solve sv;
        return solve(ray, tMin, tMax, &sv);
    }

  private:
    // The ray in normalised units (the torus scaled by 1/L): p(s) = o + s u with |u| = 1 and o
    // the ray's point closest to the centre, so |o| <= 1 for any ray that can hit and all roots
    // have |s| <= 1. Scaling keeps the quartic's coefficients O(1) for every size and ratio;
    // recentring keeps them O(1) for every distance (with the raw origin at distance D the
    // coefficients grow like D^4 and the roots drown in the cancellation, the naive method's
    // failure far away).
    struct Solve {
        Vec3d o, u;
        double s = 0;  // the root
        double t = 0;  // as the caller's ray parameter
    };

    // F along the ray, evaluated on its factors at the point p(s) rather than from the expanded
    // coefficients: the sign decisions (is this critical point below zero? which side of the
    // root is this iterate?) are then as exact as inside() (see there), which is what lets a ray
    // tangent to the inner or outer equator by 1e-13 of the torus' size be told from one that
    // misses. Points outside the padded search interval have f1 >= 2^-40 (see solve), far above
    // the ~2^-50 error of this evaluation, so the interval's ends are classified correctly.
    double evalF(const Vec3d& o, const Vec3d& u, double s) const {
        Vec3d p = o + u * s;
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        double yy = p.y * p.y - normMinor_ * normMinor_;
        double f1 = (rho - normMajor_) * (rho - normMajor_) + yy;
        double f2 = (rho + normMajor_) * (rho + normMajor_) + yy;
        return f1 * f2;
    }

    // Root isolation after Yuksel, "High-Performance Polynomial Root Finding for Graphics" (HPG
    // 2022): the critical points of a polynomial split its interval into pieces on which it is
    // monotonic, so each piece holds at most one root, found by a bracketed search; the critical
    // points are the roots of the derivative, found the same way one degree down, down to the
    // quadratic's closed form. Unlike a closed-form (Ferrari) solve, nothing here cancels
    // catastrophically when roots pair up: a tangent ray's two roots are found as soon as F at
    // the critical point between them is evaluated as negative, and near-double roots are
    // bracketed, not lost to a negative discriminant. Roots come out sorted.
    bool solve(const glint::Ray& ray, float tMin, float tMax, Solve* out) const {
        Vec3d d(ray.d);
        double dn = glint::length(d);
        if (!(dn > 0) || std::isinf(dn)) return false;
        Vec3d u = d / dn;
        Vec3d o0 = Vec3d(ray.o) / outerRadius_;
        double t0 = -glint::dot(o0, u) / glint::dot(u, u);
        Vec3d o = o0 + u * t0;
        // t0 + s is the distance along u in units of L; the caller's t is in units of |d|.
        double tScale = outerRadius_ / dn;

        // Search interval: the ray within the bounding sphere |p| <= 1 and the slab |y| <= m,
        // each widened by mu = 2^-20. No torus point is outside the exact sphere or slab, so the
        // widening only enlarges the bracket; it is there so that F at the bracket's ends is
        // safely positive: a point at distance 1 + mu from the centre is at least m + mu from the
        // centre circle (radius M = 1 - m), and one at |y| = m + mu at least that far from it in
        // y alone, so f1 >= 2 m mu + mu^2 >= 2^-40 there, against an evaluation error of ~2^-50.
        constexpr double kMu = 0x1p-20;
        double a = glint::dot(u, u), b = glint::dot(o, u);
        double sLo, sHi;
        double rs = 1 + kMu;
        if (glint::solveQuadratic(a, 2 * b, glint::dot(o, o) - rs * rs, &sLo, &sHi) < 2)
            return false;
        double ys = normMinor_ + kMu;
        if (u.y != 0) {
            double y0 = (-ys - o.y) / u.y, y1 = (ys - o.y) / u.y;
            if (y0 > y1) std::swap(y0, y1);
            sLo = std::max(sLo, y0);
            sHi = std::min(sHi, y1);
        } else if (std::abs(o.y) > ys) {
            return false;
        }
        if (!(sLo < sHi)) return false;
        // Rounding to float is monotonic, so a root whose double t is below tMin (above tMax)
        // rounds to at most tMin (at least tMax) and is out of range.
        if ((t0 + sHi) * tScale < double(tMin) || (t0 + sLo) * tScale > double(tMax)) return false;

        // F(s) = G^2 - 4 M^2 H with G = |p|^2 + M^2 - m^2, H = x^2 + z^2 along the ray.
        double k = glint::dot(o, o) + normMajor_ * normMajor_ - normMinor_ * normMinor_;
        double A = u.x * u.x + u.z * u.z, B = o.x * u.x + o.z * u.z, C = o.x * o.x + o.z * o.z;
        double M2 = normMajor_ * normMajor_;
        double c[5] = {k * k - 4 * M2 * C, 4 * b * k - 8 * M2 * B,
                       4 * b * b + 2 * a * k - 4 * M2 * A, 4 * a * b, a * a};
        double d3[4] = {c[1], 2 * c[2], 3 * c[3], 4 * c[4]};  // F'
        // |s| <= 1 + mu: the double resolution of the problem is a few ulps of 1.
        const double tol = 4 * std::numeric_limits<double>::epsilon();

        // The critical points of F' (roots of F'', a quadratic), then those of F (roots of F',
        // one per monotonic piece of F' where it changes sign).
        double part[4] = {sLo};
        int np = 1;
        double q0, q1;
        if (glint::solveQuadratic(3 * d3[3], 2 * d3[2], d3[1], &q0, &q1) == 2) {
            if (q0 > sLo && q0 < sHi) part[np++] = q0;
            if (q1 > sLo && q1 < sHi && q1 > q0) part[np++] = q1;
        }
        part[np++] = sHi;
        double crit[5] = {sLo};
        int nc = 1;
        auto f3 = [&](double s) { return glint::horner(d3, s); };
        auto f2 = [&](double s) { return d3[1] + s * (2 * d3[2] + s * 3 * d3[3]); };
        double va = f3(part[0]);
        for (int i = 0; i + 1 < np; ++i) {
            double vb = f3(part[i + 1]);
            if ((va < 0) != (vb < 0))
                crit[nc++] = glint::bracketedRoot(f3, f2, part[i], part[i + 1], va < 0, tol);
            va = vb;
        }
        crit[nc++] = sHi;

        // Roots of F: one per monotonic piece whose ends lie on different sides of the surface.
        auto fq = [&](double s) { return evalF(o, u, s); };
        auto dq = [&](double s) { return glint::horner(d3, s); };
        bool negA = fq(crit[0]) < 0;
        for (int i = 0; i + 1 < nc; ++i) {
            if ((t0 + crit[i]) * tScale > double(tMax)) return false;
            bool negB = fq(crit[i + 1]) < 0;
            if (negA != negB) {
                if ((t0 + crit[i + 1]) * tScale >= double(tMin)) {
                    double s = glint::bracketedRoot(fq, dq, crit[i], crit[i + 1], negA, tol);
                    double t = (t0 + s) * tScale;
                    if (glint::inOpenRange(t, tMin, tMax)) {
                        out->o = o;
                        out->u = u;
                        out->s = s;
                        out->t = t;
                        return true;
                    }
                    if (float(t) >= tMax) return false;
                }
            }
            negA = negB;
        }
        return false;
    }

    void fillHit(const Solve& sv, glint::ShapeHit* hit) const {
        // Project the root's point onto the surface in closed form: the nearest point of the
        // centre circle, c = M (x, 0, z) / rho, and then the point at distance m from c towards p.
        // That is exact up to rounding however far p(s) is from the surface (the one Newton step
        // along grad F it replaces is only exact to first order), and the direction p - c is the
        // normal: on the outer surface grad F = f2 grad f1 = 2 f2 (p - c) with f2 > 0. On the
        // lemon (only for minor > major) the surface is the sphere of radius m about the opposite
        // circle point, where grad F = f1 grad f2 with f1 < 0: the normal points into the lemon,
        // out of the solid.
        Vec3d p = sv.o + sv.u * sv.s;
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        // On the axis (only the spindle's cusps) any azimuth will do.
        double cx = rho > 0 ? p.x / rho : 1, cz = rho > 0 ? p.z / rho : 0;
        double yy = p.y * p.y - normMinor_ * normMinor_;
        double f1 = (rho - normMajor_) * (rho - normMajor_) + yy;
        double f2 = (rho + normMajor_) * (rho + normMajor_) + yy;
        bool lemon = std::abs(f2) < std::abs(f1);
        double side = lemon ? -1 : 1;
        Vec3d c{side * normMajor_ * cx, 0, side * normMajor_ * cz};
        Vec3d v = p - c;
        double lv = glint::length(v);
        Vec3d n = lv > 0 ? v / lv : Vec3d{cx, 0, cz};
        Vec3d q = (c + n * normMinor_) * outerRadius_;
        hit->t = float(sv.t);
        hit->p = Vec3f(q);
        // Error bound. Rounding in the projection: rho and the circle point carry a relative
        // error of ~5 eps_double, v ~1 more, the normalisation ~3 more, and adding c back and
        // scaling by L (with M L and m L within an ulp of R and r) ~3 more: each coordinate of q
        // lies within gammaD(16) (R + r) of the exact torus, an absolute bound since the
        // projection's error is relative to the problem's size, not to |q| (q.y ~ 0 at the
        // equators). Rounding q to float adds gamma(1) |p| per axis. The error of the root s
        // does not enter: the projection lands on the surface wherever p(s) is.
        double abs16 = glint::gammaD(16) * outerRadius_;
        for (int i = 0; i < 3; ++i)
            hit->pError[i] = glint::nextFloatUp(
                float(abs16 + double(glint::gamma(1)) * double(std::abs(hit->p[i]))));
        Vec3f nf(lemon ? -n : n);
        hit->ng = hit->ns = nf;
        // Principal radii: the tube's r, and rho / |cos| >= rho round the axis (the distance of
        // the hit from the axis), for the host's curvature sag term.
        double qRho = std::sqrt(q.x * q.x + q.z * q.z);
        hit->curvatureRadius =
            glint::nextFloatDown(float(std::min(normMinor_ * outerRadius_, qRho)));
        double phi = std::atan2(p.z, p.x);
        if (phi < 0) phi += 2 * glint::kPiD;
        double theta = std::atan2(p.y, rho - normMajor_);
        if (theta < 0) theta += 2 * glint::kPiD;
        hit->uv = {std::min(float(phi / (2 * glint::kPiD)), 1.f),
                   std::min(float(theta / (2 * glint::kPiD)), 1.f)};
    }

    // The textbook: the quartic's coefficients for the raw ray in float, Ferrari's closed form
    // in float, p = o + t d, and an error bound that ignores t's error.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        const Vec3f& o = ray.o;
        const Vec3f& d = ray.d;
        float R2 = majorRadius_ * majorRadius_;
        float a = glint::dot(d, d), m = glint::dot(o, d);
        float k = glint::dot(o, o) + R2 - minorRadius_ * minorRadius_;
        float c[5] = {k * k - 4 * R2 * (o.x * o.x + o.z * o.z),
                      4 * m * k - 8 * R2 * (o.x * d.x + o.z * d.z),
                      4 * m * m + 2 * a * k - 4 * R2 * (d.x * d.x + d.z * d.z), 4 * a * m, a * a};
        if (c[4] == 0) return false;
        float s[4];
        int n = solveQuarticF(c, s);
        float t = std::numeric_limits<float>::infinity();
        for (int i = 0; i < n; ++i)
            if (s[i] > tMin && s[i] < tMax && s[i] < t) t = s[i];
        if (!(t < tMax)) return false;
        Vec3f p = o + d * t;
        float G = glint::dot(p, p) + R2 - minorRadius_ * minorRadius_;
        Vec3f grad = p * (4 * G) - Vec3f{p.x, 0, p.z} * (8 * R2);
        Vec3f nrm = glint::normalize(grad);
        hit->t = t;
        hit->p = p;
        hit->pError = glint::abs(p) * glint::gamma(1);
        hit->ng = hit->ns = nrm;
        float phi = std::atan2(p.z, p.x);
        if (phi < 0) phi += 2 * glint::kPi;
        float theta = std::atan2(p.y, std::sqrt(p.x * p.x + p.z * p.z) - majorRadius_);
        if (theta < 0) theta += 2 * glint::kPi;
        hit->uv = {phi / (2 * glint::kPi), theta / (2 * glint::kPi)};
        return true;
    }

    float majorRadius_, minorRadius_;  // R and r, as given
    glint::IntersectMethod method_;
    double outerRadius_;            // L = R + r
    double normMajor_, normMinor_;  // M = R / L and m = r / L
};

constexpr glint::ParamSpec kParams[] = {
    {"major_radius", glint::ParamType::Float, "1", "radius of the tube's centre circle (> 0)"},
    {"minor_radius", glint::ParamType::Float, "0.25", "radius of the tube (> 0)"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float Ferrari solver)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "torus", "analytic torus about the y axis (a closed solid)",
             kParams, Torus::create)
