// SPDX-License-Identifier: Apache-2.0
// fresnelDielectric against Fresnel's equations in their sine/tangent form, evaluated in long
// double from the angles (a different formula from the one under test, which works with
// cosines), at oblique incidence from both sides of the boundary, at Brewster's angle, at the
// critical angle, and against the reciprocity of a dielectric boundary.
#include <glint/shading.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>

// EXPECT_NEAR in long double: gtest's would round both sides to double first.
#define EXPECT_NEAR_REAL(a, b, tolerance)                                              \
    EXPECT_LE(std::abs((long double)(a) - (long double)(b)), (long double)(tolerance)) \
        << #a " vs " #b

namespace {

using Real = long double;
constexpr Real kPi = 3.14159265358979323846264338327950288L;

Real radians(Real degrees) {
    return degrees * kPi / 180;
}

// Unpolarised reflectance at incidence angle thetaI (from the normal) on a boundary of relative
// index eta = n_transmitted / n_incident, from Fresnel's equations in terms of the angles:
// r_s = -sin(i - t) / sin(i + t), r_p = tan(i - t) / tan(i + t). Undefined at normal incidence
// (0 / 0), where the limit ((eta - 1) / (eta + 1))^2 is tested separately.
Real textbookReflectance(Real thetaI, Real eta) {
    Real sinT = std::sin(thetaI) / eta;
    if (sinT >= 1) return 1;
    Real thetaT = std::asin(sinT);
    Real rs = -std::sin(thetaI - thetaT) / std::sin(thetaI + thetaT);
    Real rp = std::tan(thetaI - thetaT) / std::tan(thetaI + thetaT);
    return (rs * rs + rp * rp) / 2;
}

// Error bound of the float implementation. Its dozen operations each round once on values of
// order 1, so R carries an absolute error of a few FLT_EPSILON, except that cos t =
// sqrt(1 - sin^2 t) loses digits as cos t -> 0 (leaving a dense medium near the critical angle):
// sin^2 t = (1 - cos^2 i) / eta^2 carries an absolute error of about FLT_EPSILON / eta^2, so cos t
// one of about FLT_EPSILON / (eta^2 cos t), and R, whose derivative in cos t is of order 1,
// inherits it. A factor of 4 over that estimate; any error in the formula itself moves R by
// 10^-3 or more.
float tolerance(float cosThetaI, float eta) {
    Real eta2 = Real(eta) * Real(eta);
    Real sin2T = (1 - Real(cosThetaI) * Real(cosThetaI)) / eta2;
    Real cosT = std::sqrt(std::max<Real>(0, 1 - sin2T));
    return float(4 * FLT_EPSILON * (1 + 1 / (eta2 * cosT)));
}

// The reference at the angle whose cosine is exactly the float the implementation is given, so
// only the implementation's own arithmetic is measured.
Real referenceAt(float cosThetaI, float eta) {
    return textbookReflectance(std::acos(Real(cosThetaI)), Real(eta));
}

TEST(Fresnel, GlassAtFortyFiveDegreesAndBrewstersAngle) {
    // Closed forms for n = 1.5. At 45 degrees cos t = sqrt(7) / 3, r_s = (2 sqrt(14) - 9) / 5 and
    // r_p = r_s^2 (Abeles), so R = (r_s^2 + r_s^4) / 2 = 0.050240. At Brewster's angle atan(1.5)
    // r_p vanishes and r_s = (1 - n^2) / (1 + n^2) = -5/13, so R = 25/338 = 0.073964.
    Real rs45 = (2 * std::sqrt(Real(14)) - 9) / 5;
    Real r45 = (rs45 * rs45 + rs45 * rs45 * rs45 * rs45) / 2;
    float cos45 = float(std::cos(radians(45)));
    EXPECT_NEAR_REAL(glint::fresnelDielectric(cos45, 1.5f), r45, tolerance(cos45, 1.5f));
    EXPECT_NEAR_REAL(r45, 0.050240L, 5e-7L);  // the published value, to its six decimals
    float cosBrewster = float(std::cos(std::atan(Real(1.5))));
    EXPECT_NEAR_REAL(glint::fresnelDielectric(cosBrewster, 1.5f), Real(25) / 338,
                     tolerance(cosBrewster, 1.5f));
    // The sine/tangent reference agrees with both closed forms.
    EXPECT_NEAR_REAL(textbookReflectance(radians(45), 1.5L), r45, 1e-15L);
    EXPECT_NEAR_REAL(textbookReflectance(std::atan(Real(1.5)), 1.5L), Real(25) / 338, 1e-15L);
}

TEST(Fresnel, MatchesTheTextbookFormulaEnteringGlass) {
    for (float eta : {1.5f, 1.33f, 2.4f})
        for (int degrees = 1; degrees < 90; ++degrees) {
            float cosI = float(std::cos(radians(degrees)));
            EXPECT_NEAR_REAL(glint::fresnelDielectric(cosI, eta), referenceAt(cosI, eta),
                             tolerance(cosI, eta))
                << "eta " << eta << " at " << degrees << " degrees";
        }
}

TEST(Fresnel, MatchesTheTextbookFormulaLeavingGlass) {
    // From the dense side, up to the critical angle asin(1 / 1.5) = 41.81 degrees; beyond it,
    // total internal reflection.
    const float eta = 1 / 1.5f;
    const Real critical = std::asin(Real(eta));
    int refracted = 0, reflected = 0;
    for (int tenths = 1; tenths < 900; ++tenths) {
        float cosI = float(std::cos(radians(Real(tenths) / 10)));
        if (std::acos(Real(cosI)) < critical) {
            EXPECT_NEAR_REAL(glint::fresnelDielectric(cosI, eta), referenceAt(cosI, eta),
                             tolerance(cosI, eta))
                << "leaving at " << tenths / 10.0 << " degrees";
            ++refracted;
        } else {
            EXPECT_EQ(glint::fresnelDielectric(cosI, eta), 1.f)
                << "leaving at " << tenths / 10.0 << " degrees";
            ++reflected;
        }
    }
    EXPECT_EQ(refracted, 418);
    EXPECT_EQ(reflected, 481);
    // Leaving glass at the internal Brewster angle atan(1 / 1.5): the parallel term vanishes
    // here too, R = 25/338, as outside (the two Brewster angles are a refracted pair).
    float cosBrewster = float(std::cos(std::atan(Real(eta))));
    EXPECT_NEAR_REAL(glint::fresnelDielectric(cosBrewster, eta), Real(25) / 338,
                     tolerance(cosBrewster, eta));
}

TEST(Fresnel, NormalIncidenceIsTheSquaredIndexContrast) {
    for (float eta : {1.5f, 1 / 1.5f, 2.f, 0.5f, 1.33f}) {
        Real r = (Real(eta) - 1) / (Real(eta) + 1);
        EXPECT_NEAR_REAL(glint::fresnelDielectric(1, eta), r * r, tolerance(1, eta))
            << "eta " << eta;
    }
    // No boundary, no reflection, at any angle.
    for (int degrees = 0; degrees < 90; degrees += 10)
        EXPECT_NEAR_REAL(glint::fresnelDielectric(float(std::cos(radians(degrees))), 1), 0.f,
                         tolerance(1, 1))
            << degrees;
}

TEST(Fresnel, ReflectanceIsTheSameFromBothSidesOfARefractedPair) {
    // Stokes reciprocity: a ray entering at theta_i and one leaving at the refracted theta_t see
    // the same reflectance. For eta = 2^k the pair cos t = 1 - 2^-(2k+1), cos i = 2^-(k+1)
    // satisfies Snell's law exactly (cos^2 i = 1 - eta^2 (1 - cos^2 t)), and eta, 1/eta and both
    // cosines are exact in float: the two calls describe exactly the same boundary and rays.
    // (Beyond eta = 8, far past any dielectric, float's 1 - cos^2 near normal incidence is too
    // coarse for the leaving side.)
    for (int k = 1; k <= 3; ++k) {
        float eta = std::ldexp(1.f, k);
        float cosT = 1 - std::ldexp(1.f, -(2 * k + 1)), cosI = std::ldexp(1.f, -(k + 1));
        ASSERT_EQ(Real(cosI) * cosI, 1 - Real(eta) * eta * (1 - Real(cosT) * cosT)) << k;
        float entering = glint::fresnelDielectric(cosI, eta);
        float leaving = glint::fresnelDielectric(cosT, 1 / eta);
        EXPECT_NEAR_REAL(entering, leaving, tolerance(cosI, eta) + tolerance(cosT, 1 / eta))
            << "eta " << eta;
        EXPECT_NEAR_REAL(entering, referenceAt(cosI, eta), tolerance(cosI, eta)) << "eta " << eta;
    }
}

TEST(Fresnel, TotalInternalReflectionStartsAtTheCriticalAngle) {
    const float eta = 1 / 1.5f;
    // The float nearest the cosine of the critical angle sqrt(1 - eta^2) is within half an ulp of
    // it, so its neighbours are strictly on either side.
    float cosCritical = float(std::sqrt(1 - Real(eta) * Real(eta)));
    EXPECT_EQ(glint::fresnelDielectric(std::nextafter(cosCritical, 0.f), eta), 1.f);
    EXPECT_LT(glint::fresnelDielectric(std::nextafter(cosCritical, 1.f), eta), 1.f);
    // Just inside the critical angle R climbs steeply but continuously towards 1.
    for (Real hundredths : {1, 2, 5, 10}) {
        float cosI = float(std::cos(std::asin(Real(eta)) - radians(hundredths / 100)));
        EXPECT_NEAR_REAL(glint::fresnelDielectric(cosI, eta), referenceAt(cosI, eta),
                         tolerance(cosI, eta))
            << hundredths / 100 << " degrees inside";
    }
    // Grazing from outside reflects everything.
    EXPECT_NEAR_REAL(glint::fresnelDielectric(0, 1.5f), 1.f, tolerance(0, 1.5f));
}

}  // namespace
