// SPDX-License-Identifier: Apache-2.0
#include <glint/math.h>

#include <stdexcept>

namespace glint {

namespace {

// Inverse of the affine matrix [A t; 0 1] as [A^-1, -A^-1 t; 0 1], A^-1 by cofactors.
bool invertAffine(const Matrix4& m, Matrix4* out) {
    const auto& a = m.m;
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
    double inv = 1.0 / det;
    Matrix4 r;
    r.m[0][0] = c00 * inv;
    r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv;
    r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
    r.m[1][0] = c01 * inv;
    r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv;
    r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
    r.m[2][0] = c02 * inv;
    r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv;
    r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
    for (int i = 0; i < 3; ++i)
        r.m[i][3] = -(r.m[i][0] * a[0][3] + r.m[i][1] * a[1][3] + r.m[i][2] * a[2][3]);
    *out = r;
    return true;
}

}  // namespace

Transform::Transform(const Matrix4& m) : m_(m) {
    if (m.m[3][0] != 0 || m.m[3][1] != 0 || m.m[3][2] != 0 || m.m[3][3] != 1)
        throw std::domain_error("matrix is not affine (last row must be 0 0 0 1)");
    if (!invertAffine(m, &inv_)) throw std::domain_error("matrix is singular");
}

Transform Transform::translate(const Vec3d& t) {
    Matrix4 m, inv;
    m.m[0][3] = t.x, m.m[1][3] = t.y, m.m[2][3] = t.z;
    inv.m[0][3] = -t.x, inv.m[1][3] = -t.y, inv.m[2][3] = -t.z;
    return {m, inv};
}

Transform Transform::scale(const Vec3d& s) {
    if (s.x == 0 || s.y == 0 || s.z == 0) throw std::domain_error("scale by zero is singular");
    Matrix4 m, inv;
    m.m[0][0] = s.x, m.m[1][1] = s.y, m.m[2][2] = s.z;
    inv.m[0][0] = 1 / s.x, inv.m[1][1] = 1 / s.y, inv.m[2][2] = 1 / s.z;
    return {m, inv};
}

Transform Transform::rotate(double degrees, const Vec3d& axis) {
    double len = std::sqrt(dot(axis, axis));
    if (!(len > 0)) throw std::domain_error("rotation axis has zero length");
    Vec3d a = axis / len;
    double theta = degrees * (kPiD / 180.0);
    double s = std::sin(theta), c = std::cos(theta);
    Matrix4 m;
    m.m[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
    m.m[0][1] = a.x * a.y * (1 - c) - a.z * s;
    m.m[0][2] = a.x * a.z * (1 - c) + a.y * s;
    m.m[1][0] = a.x * a.y * (1 - c) + a.z * s;
    m.m[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
    m.m[1][2] = a.y * a.z * (1 - c) - a.x * s;
    m.m[2][0] = a.x * a.z * (1 - c) - a.y * s;
    m.m[2][1] = a.y * a.z * (1 - c) + a.x * s;
    m.m[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
    // A rotation's inverse is its transpose.
    Matrix4 inv;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) inv.m[i][j] = m.m[j][i];
    return {m, inv};
}

Vec3f Transform::point(const Vec3f& p, const Vec3f& pError, Vec3f* pErrorOut) const {
    Vec3d r = point(Vec3d(p));
    Vec3f out(r);
    // The input error propagates through |A|. The products are formed in double (gammaD(4) of
    // the magnitude) and rounded to float once (half an ulp of the result). One more
    // kMachineEpsilon of the magnitude covers consumers that apply this matrix rounded to float,
    // as Embree's instances do: the surface a spawned ray is traced against moved by that much.
    for (int i = 0; i < 3; ++i) {
        double propagated = std::abs(m_.m[i][0]) * pError.x + std::abs(m_.m[i][1]) * pError.y +
                            std::abs(m_.m[i][2]) * pError.z;
        double magnitude = std::abs(m_.m[i][0] * p.x) + std::abs(m_.m[i][1] * p.y) +
                           std::abs(m_.m[i][2] * p.z) + std::abs(m_.m[i][3]);
        double rounding =
            (gammaD(4) + kMachineEpsilon) * magnitude + std::abs(out[i]) * kMachineEpsilon;
        (*pErrorOut)[i] = float((propagated + rounding) * (1 + gammaD(2)));
        // Round the bound itself up so that it stays conservative in float.
        (*pErrorOut)[i] = nextFloatUp((*pErrorOut)[i]);
    }
    return out;
}

Bounds3f Transform::bounds(const Bounds3f& b) const {
    Bounds3f r;
    if (b.empty()) return r;
    for (int corner = 0; corner < 8; ++corner) {
        Vec3d c{(corner & 1) ? b.upper.x : b.lower.x, (corner & 2) ? b.upper.y : b.lower.y,
                (corner & 4) ? b.upper.z : b.lower.z};
        Vec3d q = point(c);
        // Round outwards: bounds must contain every transformed point.
        r.extend(
            Vec3f{nextFloatDown(float(q.x)), nextFloatDown(float(q.y)), nextFloatDown(float(q.z))});
        r.extend(Vec3f{nextFloatUp(float(q.x)), nextFloatUp(float(q.y)), nextFloatUp(float(q.z))});
    }
    return r;
}

}  // namespace glint
