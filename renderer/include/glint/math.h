// SPDX-License-Identifier: Apache-2.0
// Small value types that cross the plugin boundary: vectors, colours, bounds, rays and affine
// transforms, plus the floating-point error-bound helpers every intersector needs.
#pragma once

#include <glint/api.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace glint {

template <typename T>
struct Vec3 {
    T x = 0, y = 0, z = 0;
    constexpr Vec3() = default;
    constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    template <typename U>
    constexpr explicit Vec3(const Vec3<U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}
    constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3 operator*(T s) const { return {x * s, y * s, z * s}; }
    constexpr Vec3 operator/(T s) const { return {x / s, y / s, z / s}; }
    constexpr Vec3 operator*(const Vec3& o) const { return {x * o.x, y * o.y, z * o.z}; }
    constexpr Vec3& operator+=(const Vec3& o) { return *this = *this + o; }
    constexpr Vec3& operator-=(const Vec3& o) { return *this = *this - o; }
    constexpr Vec3& operator*=(T s) { return *this = *this * s; }
    constexpr bool operator==(const Vec3& o) const = default;
};
template <typename T>
constexpr Vec3<T> operator*(T s, const Vec3<T>& v) {
    return v * s;
}

using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;

template <typename T>
constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <typename T>
constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    // Double precision for the float version avoids catastrophic cancellation (pbrt-v4).
    if constexpr (std::is_same_v<T, float>) {
        double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z;
        return {float(ay * bz - az * by), float(az * bx - ax * bz), float(ax * by - ay * bx)};
    } else {
        return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    }
}
template <typename T>
inline T length(const Vec3<T>& v) {
    return std::sqrt(dot(v, v));
}
template <typename T>
inline Vec3<T> normalize(const Vec3<T>& v) {
    return v / length(v);
}
template <typename T>
constexpr Vec3<T> abs(const Vec3<T>& v) {
    return {v.x < 0 ? -v.x : v.x, v.y < 0 ? -v.y : v.y, v.z < 0 ? -v.z : v.z};
}
template <typename T>
constexpr Vec3<T> min(const Vec3<T>& a, const Vec3<T>& b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
template <typename T>
constexpr Vec3<T> max(const Vec3<T>& a, const Vec3<T>& b) {
    return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
template <typename T>
constexpr T maxComponent(const Vec3<T>& v) {
    return std::max(v.x, std::max(v.y, v.z));
}
/// Flips `n` to lie in the hemisphere of `v`.
template <typename T>
constexpr Vec3<T> faceForward(const Vec3<T>& n, const Vec3<T>& v) {
    return dot(n, v) < 0 ? -n : n;
}

struct Vec2f {
    float x = 0, y = 0;
    constexpr Vec2f operator+(const Vec2f& o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2f operator-(const Vec2f& o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2f operator*(float s) const { return {x * s, y * s}; }
};

/// Linear RGB radiance or reflectance, scene-referred (Rec.709 primaries).
struct Colour {
    float r = 0, g = 0, b = 0;
    constexpr Colour() = default;
    constexpr Colour(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
    constexpr explicit Colour(float v) : r(v), g(v), b(v) {}
    constexpr Colour operator+(const Colour& o) const { return {r + o.r, g + o.g, b + o.b}; }
    constexpr Colour operator*(const Colour& o) const { return {r * o.r, g * o.g, b * o.b}; }
    constexpr Colour operator*(float s) const { return {r * s, g * s, b * s}; }
    constexpr Colour& operator+=(const Colour& o) { return *this = *this + o; }
    constexpr Colour& operator*=(const Colour& o) { return *this = *this * o; }
    constexpr Colour& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Colour& o) const = default;
    constexpr float maxComponent() const { return std::max(r, std::max(g, b)); }
    constexpr bool isBlack() const { return r == 0 && g == 0 && b == 0; }
};
constexpr Colour operator*(float s, const Colour& c) {
    return c * s;
}
/// Luminance of a linear Rec.709 colour: what "brighter" means for light selection and Russian
/// roulette.
constexpr float luminance(const Colour& c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

struct Bounds3f {
    Vec3f lower{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
                std::numeric_limits<float>::infinity()};
    Vec3f upper{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                -std::numeric_limits<float>::infinity()};
    constexpr void extend(const Vec3f& p) {
        lower = min(lower, p);
        upper = max(upper, p);
    }
    constexpr void extend(const Bounds3f& b) {
        lower = min(lower, b.lower);
        upper = max(upper, b.upper);
    }
    constexpr bool empty() const {
        return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z;
    }
};

/// A ray o + t d. `d` need not be normalised: t is then measured in units of |d|.
struct Ray {
    Vec3f o;
    Vec3f d;
};

// ---- Floating-point error analysis (Higham; pbrt-v4 section 6.8) --------------------------------

inline constexpr float kMachineEpsilon = std::numeric_limits<float>::epsilon() * 0.5f;
/// gamma(n) bounds the relative error of n successive rounded float operations.
constexpr float gamma(int n) {
    return (float(n) * kMachineEpsilon) / (1 - float(n) * kMachineEpsilon);
}
inline constexpr double kMachineEpsilonD = std::numeric_limits<double>::epsilon() * 0.5;
constexpr double gammaD(int n) {
    return (double(n) * kMachineEpsilonD) / (1 - double(n) * kMachineEpsilonD);
}

inline float nextFloatUp(float v) {
    if (std::isinf(v) && v > 0.f) return v;
    if (v == -0.f) v = 0.f;
    uint32_t ui = std::bit_cast<uint32_t>(v);
    ui = v >= 0 ? ui + 1 : ui - 1;
    return std::bit_cast<float>(ui);
}
inline float nextFloatDown(float v) {
    if (std::isinf(v) && v < 0.f) return v;
    if (v == 0.f) v = -0.f;
    uint32_t ui = std::bit_cast<uint32_t>(v);
    ui = v > 0 ? ui - 1 : ui + 1;
    return std::bit_cast<float>(ui);
}

/// Moves `p` off a surface with unit normal `n` so that it lies beyond the box `p ± pError` on
/// the side that `w` points to. The new origin then cannot re-intersect the surface it left
/// (pbrt-v4 OffsetRayOrigin): the offset is the error bound itself, never a fixed epsilon.
inline Vec3f offsetRayOrigin(const Vec3f& p, const Vec3f& pError, const Vec3f& n, const Vec3f& w) {
    float d = dot(abs(n), pError);
    Vec3f offset = n * d;
    if (dot(w, n) < 0) offset = -offset;
    // A component whose offset is below half an ulp of p would only be moved by the rounding
    // step below: a whole ulp *along* the surface, which near a small curved surface far from the
    // origin carries the point back across it. Drop such components and scale up the others so
    // that the offset along n is still d.
    float keptWeight = 0;
    bool keep[3];
    for (int i = 0; i < 3; ++i) {
        float ulp = nextFloatUp(std::abs(p[i])) - std::abs(p[i]);
        keep[i] = std::abs(offset[i]) >= 0.5f * ulp;
        if (keep[i]) keptWeight += n[i] * n[i];
    }
    if (keptWeight > 0)
        for (int i = 0; i < 3; ++i) offset[i] = keep[i] ? offset[i] / keptWeight : 0.f;
    Vec3f po = p + offset;
    // Round away from the surface, so that the rounding of p + offset cannot undo the offset.
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0)
            po[i] = nextFloatUp(po[i]);
        else if (offset[i] < 0)
            po[i] = nextFloatDown(po[i]);
    }
    return po;
}

// ---- Affine transforms -------------------------------------------------------------------------

/// Row-major 4x4 matrix with its inverse; the bottom row is assumed to be (0, 0, 0, 1).
struct Matrix4 {
    double m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    Matrix4 operator*(const Matrix4& o) const {
        Matrix4 r;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
                double s = 0;
                for (int k = 0; k < 4; ++k) s += m[i][k] * o.m[k][j];
                r.m[i][j] = s;
            }
        return r;
    }
    bool operator==(const Matrix4&) const = default;
};

/// An affine transform with its inverse. Names of transforms say their direction, e.g.
/// `renderFromObject` maps object-space points into render space (pbrt-v4 convention).
class GLINT_API Transform {
  public:
    Transform() = default;
    /// Throws std::domain_error when `m` is singular.
    explicit Transform(const Matrix4& m);
    Transform(const Matrix4& m, const Matrix4& inv) : m_(m), inv_(inv) {}

    static Transform translate(const Vec3d& t);
    static Transform scale(const Vec3d& s);
    /// Rotation by `degrees` about `axis` (right-handed).
    static Transform rotate(double degrees, const Vec3d& axis);

    Transform operator*(const Transform& o) const { return {m_ * o.m_, o.inv_ * inv_}; }
    Transform inverse() const { return {inv_, m_}; }
    const Matrix4& matrix() const { return m_; }
    const Matrix4& inverseMatrix() const { return inv_; }
    bool isIdentity() const { return m_ == Matrix4{}; }
    /// Determinant of the linear part: negative for transforms that mirror.
    double determinant() const {
        const auto& a = m_.m;
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
               a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    }
    bool operator==(const Transform& o) const { return m_ == o.m_; }

    Vec3d point(const Vec3d& p) const {
        return {m_.m[0][0] * p.x + m_.m[0][1] * p.y + m_.m[0][2] * p.z + m_.m[0][3],
                m_.m[1][0] * p.x + m_.m[1][1] * p.y + m_.m[1][2] * p.z + m_.m[1][3],
                m_.m[2][0] * p.x + m_.m[2][1] * p.y + m_.m[2][2] * p.z + m_.m[2][3]};
    }
    Vec3d vector(const Vec3d& v) const {
        return {m_.m[0][0] * v.x + m_.m[0][1] * v.y + m_.m[0][2] * v.z,
                m_.m[1][0] * v.x + m_.m[1][1] * v.y + m_.m[1][2] * v.z,
                m_.m[2][0] * v.x + m_.m[2][1] * v.y + m_.m[2][2] * v.z};
    }
    /// Normals transform by the inverse transpose.
    Vec3d normal(const Vec3d& n) const {
        return {inv_.m[0][0] * n.x + inv_.m[1][0] * n.y + inv_.m[2][0] * n.z,
                inv_.m[0][1] * n.x + inv_.m[1][1] * n.y + inv_.m[2][1] * n.z,
                inv_.m[0][2] * n.x + inv_.m[1][2] * n.y + inv_.m[2][2] * n.z};
    }
    Vec3f point(const Vec3f& p) const { return Vec3f(point(Vec3d(p))); }
    Vec3f vector(const Vec3f& v) const { return Vec3f(vector(Vec3d(v))); }
    Vec3f normal(const Vec3f& n) const { return Vec3f(normal(Vec3d(n))); }

    /// Transforms a point known to within ±pError (per axis) and returns the bound of the result.
    /// The products are formed in double precision and rounded once to float, so the bound is the
    /// propagated input error plus that single rounding.
    Vec3f point(const Vec3f& p, const Vec3f& pError, Vec3f* pErrorOut) const;

    Bounds3f bounds(const Bounds3f& b) const;

  private:
    Matrix4 m_, inv_;
};

/// A lower bound on how `t` scales radii of curvature: sigma_min^2 / sigma_max of its linear part
/// (a curve y = x^2 / 2r mapped by x' = a x, y' = b y has radius r a^2 / b), with
/// sigma_max <= |M|_F and sigma_min >= 1 / |M^-1|_F. For ShapeHit::curvatureRadius.
inline float curvatureRadiusScale(const Transform& t) {
    if (t.isIdentity()) return 1;
    auto frobenius = [](const Matrix4& m) {
        double s = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) s += m.m[r][c] * m.m[r][c];
        return std::sqrt(s);
    };
    double sigmaMax = frobenius(t.matrix()), sigmaMin = 1 / frobenius(t.inverseMatrix());
    return nextFloatDown(float(sigmaMin * sigmaMin / sigmaMax));
}

/// pi in float, and in double for intersectors that compute angles in double (uv).
inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr double kPiD = 3.14159265358979323846;
constexpr float radians(float deg) {
    return deg * (kPi / 180.f);
}

/// Orthonormal basis around a unit vector (Duff et al. 2017).
inline void coordinateSystem(const Vec3f& n, Vec3f* s, Vec3f* t) {
    float sign = std::copysign(1.f, n.z);
    float a = -1.f / (sign + n.z);
    float b = n.x * n.y * a;
    *s = {1.f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    *t = {b, sign + n.y * n.y * a, -n.y};
}

}  // namespace glint
