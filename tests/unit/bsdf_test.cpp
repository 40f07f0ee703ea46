// SPDX-License-Identifier: Apache-2.0
// The physically based lobes of Glint's materials (plugins/materials/common) and the SDK's
// microfacet and Fresnel helpers, against references that do not share their code:
//   - sample() against pdf() by a chi-square goodness-of-fit test (pbrt-v4's and Mitsuba 3's
//     method): a theta x phi histogram of a million sampled directions against the counts that
//     pdf() predicts, integrated over each bin by adaptive Simpson quadrature;
//   - sample()'s f and pdf against eval() and pdf() at the direction it returns;
//   - reciprocity, and energy: albedos by Monte Carlo and by quadrature of eval();
//   - closed forms: Fresnel at known angles, total internal reflection, Lambert's albedo.
#include <glint/bsdf.h>
#include <glint/fresnel.h>
#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/rng.h>
#include <glint/shading.h>

#include "common/clearcoat.h"
#include "common/conductor.h"
#include "common/dielectric.h"
#include "common/energy_compensation.h"
#include "common/lambert.h"
#include "common/pbr.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace {

using glint::BsdfFlags;
using glint::BsdfSample;
using glint::Colour;
using glint::Vec2f;
using glint::Vec3f;
namespace gm = glint::materials;

constexpr double kPi = glint::kPiD;

// ---- Directions ---------------------------------------------------------------------------------

Vec3f sphericalDirection(double theta, double phi) {
    return {float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
            float(std::cos(theta))};
}
// wo at `degrees` from +z (beyond 90: below the surface), at an azimuth that lines up with no
// axis or bin edge.
Vec3f woAt(double degrees) {
    return sphericalDirection(degrees * kPi / 180, 0.7);
}
double angleBetween(const Vec3f& a, const Vec3f& b) {
    double d = double(a.x) * b.x + double(a.y) * b.y + double(a.z) * b.z;
    return std::acos(std::clamp(d, -1.0, 1.0));
}

// ---- The lobes, type-erased ---------------------------------------------------------------------

struct Lobe {
    std::function<BsdfFlags()> flags;
    std::function<Colour(const Vec3f&, const Vec3f&)> eval;
    std::function<bool(const Vec3f&, float, Vec2f, BsdfSample*)> sample;
    std::function<float(const Vec3f&, const Vec3f&)> pdf;
};
template <typename L>
Lobe erase(const L& l) {
    return {
        [l] { return l.flags(); }, [l](const Vec3f& wo, const Vec3f& wi) { return l.eval(wo, wi); },
        [l](const Vec3f& wo, float uc, Vec2f u, BsdfSample* s) { return l.sample(wo, uc, u, s); },
        [l](const Vec3f& wo, const Vec3f& wi) { return l.pdf(wo, wi); }};
}

/// A Fresnel reflectance of 1: what is left of a conductor's energy is what the single-scattering
/// microfacet model loses.
struct UnitFresnel {
    Colour operator()(float) const { return Colour(1); }
};

// Gold, as the conductor plugin's default.
const gm::ConductorFresnel kGold{{0.143119f, 0.374957f, 1.442479f},
                                 {3.98316f, 2.385721f, 1.603215f}};
const Colour kTint{0.8f, 0.5f, 0.3f};

glint::TrowbridgeReitz ggx(float roughness) {
    return glint::TrowbridgeReitz(glint::roughnessToAlpha(roughness));
}

struct Case {
    std::string name;
    Lobe lobe;
    Vec3f wo;
    /// Directions where the pdf peaks (mirror, refraction): quadrature refines around them.
    std::vector<Vec3f> peaks;
    /// Angular scale of the sharpest feature of the pdf, radians.
    double width = 1;
    /// Index for the refraction peak; 0: none.
    float eta = 0;
};

// gtest names a failing parameter by its name rather than by its bytes.
[[maybe_unused]] void PrintTo(const Case& c, std::ostream* os) {
    *os << c.name;
}

std::string caseName(std::string lobe, double degrees) {
    lobe += "_wo" + std::to_string(int(std::lround(degrees)));
    std::replace_if(
        lobe.begin(), lobe.end(), [](char c) { return !std::isalnum(c); }, '_');
    return lobe;
}

Case makeCase(const std::string& lobeName, Lobe lobe, double degrees, float alpha, float eta = 0) {
    Case c{caseName(lobeName, degrees), std::move(lobe), woAt(degrees), {}, 1, eta};
    Vec3f wo = c.wo;
    c.peaks = {{-wo.x, -wo.y, wo.z}, -wo};
    if (eta > 0) {
        Vec3f wt;
        float etap;
        if (gm::refractTwoSided(wo, {0, 0, 1}, eta, &wt, &etap)) c.peaks.push_back(wt);
    }
    // A reflection lobe is about 2 alpha wide, refraction narrows it by up to the index
    // contrast; a smooth lobe is a delta, which the pdf does not see.
    c.width = alpha < glint::TrowbridgeReitz::kSmoothAlpha ? 1 : double(alpha) / 2;
    return c;
}

std::string roughName(const char* what, float r) {
    return std::string(what) + "_r" + std::to_string(int(std::lround(r * 100)));
}

struct PbrCase {
    const char* name;
    gm::PbrParameters p;
};

// KHR_materials_clearcoat over rough and smooth bases, the coat rough or smooth (a delta lobe).
gm::PbrParameters coated(gm::PbrParameters p, float clearcoat, float clearcoatRoughness) {
    p.clearcoat = clearcoat;
    p.clearcoatRoughness = clearcoatRoughness;
    return p;
}
std::vector<PbrCase> coatedCases() {
    return {
        {"pbr_coated_plastic", coated({kTint, 0, 0.5f, 1.5f, 0}, 1, 0.3f)},
        {"pbr_coated_metal", coated({kTint, 1, 0.6f, 1.5f, 0}, 0.6f, 0.1f)},
        {"pbr_coated_smooth_coat", coated({kTint, 0, 0.7f, 1.5f, 0.4f}, 0.8f, 0)},
        {"pbr_coated_smooth_base", coated({kTint, 0.3f, 0, 1.5f, 0.5f}, 1, 0.4f)},
    };
}
// Normals of a normal-mapped base and coat, 25 and 20 degrees off the shading normal.
const Vec3f kBaseNormal = glint::normalize(Vec3f{0.4f, 0.2f, 1});
const Vec3f kCoatNormal = glint::normalize(Vec3f{-0.25f, 0.25f, 1});

/// Every non-delta lobe of every BSDF, at wo from normal to grazing incidence and from below,
/// and roughness from 0.05 to 1.
std::vector<Case> lobeCases() {
    std::vector<Case> cases;
    for (double deg : {30.0, 88.0, 120.0})
        cases.push_back(makeCase("lambert", erase(gm::Lambert(kTint)), deg, 1));
    for (float r : {0.05f, 0.3f, 0.6f, 1.f})
        for (double deg : {0.0, 45.0, 85.0, 130.0})
            cases.push_back(makeCase(roughName("conductor", r), erase(gm::Conductor(ggx(r), kGold)),
                                     deg, glint::roughnessToAlpha(r)));
    // With Kulla and Conty's compensation lobe, sampled by the cosine besides the visible normals.
    for (auto [r, deg] : {std::pair{0.3f, 45.0}, {0.3f, 130.0}, {1.f, 0.0}, {1.f, 85.0}})
        cases.push_back(makeCase(roughName("conductor_ms", r),
                                 erase(gm::Conductor(ggx(r), kGold, true)), deg,
                                 glint::roughnessToAlpha(r)));
    for (double deg : {45.0, 85.0})
        cases.push_back(makeCase("conductor_anisotropic",
                                 erase(gm::Conductor(glint::TrowbridgeReitz(0.05f, 0.4f), kGold)),
                                 deg, 0.05f));
    // From inside: 30 degrees refracts, 60 is beyond the critical angle asin(1 / 1.5) = 41.8.
    for (float r : {0.05f, 0.3f, 1.f})
        for (double deg : {0.0, 45.0, 85.0, 150.0, 120.0})
            cases.push_back(makeCase(roughName("dielectric", r),
                                     erase(gm::Dielectric(1.5f, ggx(r))), deg,
                                     glint::roughnessToAlpha(r), 1.5f));
    for (float r : {0.05f, 0.3f, 1.f})
        for (double deg : {45.0, 85.0, 135.0})
            cases.push_back(makeCase(roughName("thin_dielectric", r),
                                     erase(gm::ThinDielectric(1.5f, ggx(r))), deg,
                                     glint::roughnessToAlpha(r)));
    const PbrCase pbrs[] = {
        {"pbr_plastic", {kTint, 0, 0.5f, 1.5f, 0}},
        {"pbr_metal", {kTint, 1, 0.3f, 1.5f, 0}},
        {"pbr_half_metal_sharp", {kTint, 0.5f, 0.05f, 1.5f, 0}},
        {"pbr_transmissive", {kTint, 0, 0.6f, 1.5f, 0.7f}},
        {"pbr_smooth_transmissive", {kTint, 0.2f, 0, 1.5f, 0.5f}},
        {"pbr_specular_tinted", {kTint, 0.3f, 0.6f, 1.5f, 0.2f, 0.5f, {1, 0.5f, 2}}},
        // Every lobe: specular, diffuse, transmission and the metal's compensation.
        {"pbr_metal_ms", {kTint, 0.7f, 0.8f, 1.5f, 0.2f, 1, {1, 1, 1}, true}},
    };
    for (const PbrCase& pc : pbrs)
        for (double deg : {30.0, 80.0, 135.0})
            cases.push_back(makeCase(pc.name, erase(gm::Pbr(pc.p)), deg,
                                     glint::roughnessToAlpha(pc.p.roughness)));
    // Grazing (80 degrees) for the first only: each case is a million samples in Chi2Lobe.
    const std::vector<PbrCase> coatedPbrs = coatedCases();
    for (size_t i = 0; i < coatedPbrs.size(); ++i)
        for (double deg : {30.0, 80.0, 135.0}) {
            if (deg == 80 && i > 0) continue;
            const gm::PbrParameters& p = coatedPbrs[i].p;
            float alpha = glint::roughnessToAlpha(std::min(p.roughness, p.clearcoatRoughness));
            cases.push_back(makeCase(coatedPbrs[i].name, erase(gm::CoatedPbr(p)), deg, alpha));
        }
    // Normal-mapped: the base's and the coat's normals tilted away from the shading normal (and
    // from each other), each lobe in its own frame.
    gm::CoatedPbr mapped(coatedPbrs[0].p);
    mapped.setNormals(kBaseNormal, kCoatNormal);
    for (double deg : {30.0, 140.0}) {
        Case c = makeCase("pbr_coated_mapped", erase(mapped), deg, glint::roughnessToAlpha(0.3f));
        for (const Vec3f& n : {kBaseNormal, kCoatNormal})
            c.peaks.push_back(glint::reflect(c.wo, n));
        cases.push_back(c);
    }
    return cases;
}

/// The visible-normal distributions that the microfacet lobes sample from, as lobes of their
/// own: sample() draws wm, pdf() is D(w, wm).
std::vector<Case> distributionCases() {
    std::vector<Case> cases;
    struct D {
        const char* name;
        glint::TrowbridgeReitz d;
        double degrees;
    };
    for (const D& dc : {D{"vndf_a10", glint::TrowbridgeReitz(0.1f), 60},
                        D{"vndf_a100", glint::TrowbridgeReitz(1.f), 85},
                        D{"vndf_anisotropic", glint::TrowbridgeReitz(0.1f, 0.5f), 130}}) {
        glint::TrowbridgeReitz d = dc.d;
        Lobe lobe{[] { return BsdfFlags::GlossyReflection; },
                  [d](const Vec3f& w, const Vec3f& wm) { return Colour(d.D(w, wm)); },
                  [d](const Vec3f& w, float, Vec2f u, BsdfSample* s) {
                      s->wi = d.sampleVisibleNormal(w, u);
                      s->pdf = d.pdf(w, s->wi);
                      s->f = Colour(s->pdf);
                      s->flags = BsdfFlags::GlossyReflection;
                      return s->pdf > 0;
                  },
                  [d](const Vec3f& w, const Vec3f& wm) { return d.pdf(w, wm); }};
        Case c = makeCase(dc.name, lobe, dc.degrees, std::min(d.alphaX(), d.alphaY()));
        c.peaks = {{0, 0, 1}};
        cases.push_back(c);
    }
    return cases;
}

std::vector<Case> chi2Cases() {
    std::vector<Case> cases = lobeCases(), d = distributionCases();
    cases.insert(cases.end(), d.begin(), d.end());
    return cases;
}

// ---- Quadrature ---------------------------------------------------------------------------------

// Adaptive Simpson on [a, b] (Lyness' criterion), to an absolute error of about eps or a
// relative one of kRelative, whichever is larger. It refines at least to minDepth levels, so
// that a peak narrower than the interval is not stepped over, and stops at kMaxDepth.
template <typename F>
double simpson(const F& f, double a, double b, double fa, double fm, double fb, double whole,
               double eps, int depth, int minDepth) {
    constexpr int kMaxDepth = 16;
    constexpr double kRelative = 1e-4;
    double m = (a + b) / 2, lm = (a + m) / 2, rm = (m + b) / 2;
    double flm = f(lm), frm = f(rm);
    double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
    double delta = left + right - whole;
    if (depth >= kMaxDepth ||
        (depth >= minDepth && std::abs(delta) <= 15 * std::max(eps, kRelative * (left + right))))
        return left + right + delta / 15;
    double e = depth >= minDepth ? eps / 2 : eps;
    return simpson(f, a, m, fa, flm, fm, left, e, depth + 1, minDepth) +
           simpson(f, m, b, fm, frm, fb, right, e, depth + 1, minDepth);
}
template <typename F>
double integrate(const F& f, double a, double b, double eps, int minDepth) {
    double fa = f(a), fm = f((a + b) / 2), fb = f(b);
    return simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), eps, 0, minDepth);
}

constexpr int kThetaRes = 40, kPhiRes = 80;  // theta's bins end at the horizon (kThetaRes even)

int binOf(const Vec3f& w) {
    // In float: a sample within float's rounding of a bin edge is in either bin, as likely.
    float theta = std::acos(std::clamp(w.z, -1.f, 1.f));
    float phi = std::atan2(w.y, w.x);
    if (phi < 0) phi += 2 * glint::kPi;
    int t = std::clamp(int(theta / glint::kPi * kThetaRes), 0, kThetaRes - 1);
    int p = std::clamp(int(phi / (2 * glint::kPi) * kPhiRes), 0, kPhiRes - 1);
    return t * kPhiRes + p;
}

/// The integral of fn(w) dw over each bin of the theta x phi grid, to an absolute accuracy of
/// about eps per bin; bins near one of `peaks` are refined down to width / 2 first.
template <typename Fn>
std::vector<double> integrateBins(const Fn& fn, const std::vector<Vec3f>& peaks, double width,
                                  double eps) {
    std::vector<double> result(kThetaRes * kPhiRes);
    const double dTheta = kPi / kThetaRes, dPhi = 2 * kPi / kPhiRes;
    for (int t = 0; t < kThetaRes; ++t)
        for (int p = 0; p < kPhiRes; ++p) {
            double t0 = t * dTheta, t1 = t0 + dTheta, p0 = p * dPhi, p1 = p0 + dPhi;
            double sinMax =
                (t0 < kPi / 2 && t1 > kPi / 2) ? 1 : std::max(std::sin(t0), std::sin(t1));
            double radius = 0.5 * std::hypot(dTheta, sinMax * dPhi);
            Vec3f centre = sphericalDirection((t0 + t1) / 2, (p0 + p1) / 2);
            // Enough levels that the cells are no wider than width / 2, in each direction.
            auto levels = [&](double extent) {
                return std::clamp(int(std::ceil(std::log2(extent / (width / 2)))), 1, 10);
            };
            int thetaDepth = 1, phiDepth = 1;
            for (const Vec3f& peak : peaks)
                if (angleBetween(centre, peak) < radius + 8 * width) {
                    thetaDepth = std::max(thetaDepth, levels(dTheta));
                    phiDepth = std::max(phiDepth, levels(sinMax * dPhi));
                }
            auto inner = [&](double theta) {
                double sinTheta = std::sin(theta), cosTheta = std::cos(theta);
                if (sinTheta == 0) return 0.0;
                auto g = [&](double phi) {
                    return fn(Vec3f{float(sinTheta * std::cos(phi)),
                                    float(sinTheta * std::sin(phi)), float(cosTheta)});
                };
                return sinTheta * integrate(g, p0, p1, eps / dTheta / 8, phiDepth);
            };
            result[t * kPhiRes + p] = integrate(inner, t0, t1, eps, thetaDepth);
        }
    return result;
}

// ---- Chi-square ---------------------------------------------------------------------------------

/// Q(a, x), the regularised upper incomplete gamma function: 1 - CDF of chi-square with 2a
/// degrees of freedom at 2x. Series for P below x = a + 1, Lentz's continued fraction above.
double gammaQ(double a, double x) {
    if (x <= 0) return 1;
    double logPrefix = -x + a * std::log(x) - std::lgamma(a);
    if (x < a + 1) {
        double ap = a, term = 1 / a, sum = term;
        for (int n = 0; n < 100000 && std::abs(term) > std::abs(sum) * 1e-16; ++n) {
            ap += 1;
            term *= x / ap;
            sum += term;
        }
        return std::max(0.0, 1 - sum * std::exp(logPrefix));
    }
    const double tiny = DBL_MIN / DBL_EPSILON;
    double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
    for (int i = 1; i < 100000; ++i) {
        double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1 / d;
        double del = d * c;
        h *= del;
        if (std::abs(del - 1) < 1e-16) break;
    }
    return std::exp(logPrefix) * h;
}
double chi2PValue(double chi2, int dof) {
    return gammaQ(dof / 2.0, chi2 / 2);
}

struct Chi2 {
    double pValue = 0;
    int dof = 0;
    std::string failure;  // set when the histogram cannot come from the pdf at all
};

/// Pearson's test of observed against expected counts, pooling the bins whose expectation is
/// below 5 (in increasing order of expectation) until the pool reaches 5 (pbrt-v4 Chi2Test).
Chi2 chi2Test(const std::vector<double>& observed, const std::vector<double>& expected) {
    constexpr double kMinExpected = 5;
    std::vector<size_t> order(observed.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });
    Chi2 r;
    double chi2 = 0, pooledObs = 0, pooledExp = 0;
    int cells = 0;
    for (size_t i : order) {
        if (expected[i] == 0) {
            if (observed[i] > 0) {
                r.failure = std::to_string(observed[i]) + " samples in bin " + std::to_string(i) +
                            " of zero density";
                return r;
            }
        } else if (expected[i] < kMinExpected || (pooledExp > 0 && pooledExp < kMinExpected)) {
            pooledObs += observed[i];
            pooledExp += expected[i];
        } else {
            chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
            ++cells;
        }
    }
    if (pooledExp > 0) {
        chi2 += (pooledObs - pooledExp) * (pooledObs - pooledExp) / pooledExp;
        ++cells;
    }
    r.dof = cells - 1;
    r.pValue = r.dof > 0 ? chi2PValue(chi2, r.dof) : 1;
    return r;
}

TEST(Chi2Distribution, MatchesClosedForms) {
    // Two degrees of freedom: Q = exp(-x / 2); one: erfc(sqrt(x / 2)).
    for (double x : {0.1, 1.0, 3.0, 10.0, 40.0}) {
        EXPECT_NEAR(chi2PValue(x, 2), std::exp(-x / 2), 1e-12 * std::max(1.0, std::exp(-x / 2)))
            << x;
        EXPECT_NEAR(chi2PValue(x, 1), std::erfc(std::sqrt(x / 2)), 1e-12) << x;
    }
    // Many degrees of freedom, as the histograms have: the table's 1% point of chi-square(100),
    // 135.807, and Wilson and Hilferty's approximation of the quantiles, k (1 - 2 / (9 k) +
    // z sqrt(2 / (9 k)))^3, which is within 10^-4 of the probability from a hundred on.
    EXPECT_NEAR(chi2PValue(135.807, 100), 0.01, 1e-5);
    for (int k : {100, 1000, 3000})
        for (auto [z, q] : {std::pair{0.0, 0.5}, {2.326348, 0.01}, {-1.644854, 0.95}}) {
            double x = k * std::pow(1 - 2.0 / (9 * k) + z * std::sqrt(2.0 / (9 * k)), 3);
            EXPECT_NEAR(chi2PValue(x, k), q, 1e-4) << k << " " << q;
        }
}

class Chi2Lobe : public testing::TestWithParam<Case> {};

TEST_P(Chi2Lobe, SamplesFollowThePdf) {
    const Case& c = GetParam();
    constexpr int kSamples = 1000000;
    // Significance 0.01 over all the cases together (Sidak's correction).
    static const double kSignificance = 1 - std::pow(1 - 0.01, 1.0 / double(chi2Cases().size()));

    std::vector<double> observed(kThetaRes * kPhiRes);
    glint::Rng rng(std::hash<std::string>{}(c.name), 1);
    for (int i = 0; i < kSamples; ++i) {
        float uc = rng.uniform();
        Vec2f u{rng.uniform(), rng.uniform()};
        BsdfSample s;
        if (!c.lobe.sample(c.wo, uc, u, &s) || s.isSpecular()) continue;
        ASSERT_TRUE(std::isfinite(s.wi.x) && std::isfinite(s.wi.y) && std::isfinite(s.wi.z))
            << "sample " << i;
        ASSERT_NEAR(glint::length(s.wi), 1, 8 * FLT_EPSILON) << "sample " << i;
        observed[binOf(s.wi)] += 1;
    }
    auto pdf = [&](const Vec3f& wi) { return double(c.lobe.pdf(c.wo, wi)); };
    std::vector<double> expected = integrateBins(pdf, c.peaks, c.width, 1e-7);
    for (double& e : expected) e *= kSamples;

    Chi2 r = chi2Test(observed, expected);
    ASSERT_TRUE(r.failure.empty()) << r.failure;
    EXPECT_GT(r.pValue, kSignificance)
        << "chi-square with " << r.dof << " degrees of freedom; observed "
        << std::accumulate(observed.begin(), observed.end(), 0.0) << " samples, expected "
        << std::accumulate(expected.begin(), expected.end(), 0.0);
}

std::string paramName(const testing::TestParamInfo<Case>& info) {
    return info.param.name;
}
INSTANTIATE_TEST_SUITE_P(Bsdf, Chi2Lobe, testing::ValuesIn(chi2Cases()), paramName);

// ---- sample() against eval() and pdf() ----------------------------------------------------------

float relativeError(double a, double b) {
    double scale = std::max(std::abs(a), std::abs(b));
    return scale == 0 ? 0.f : float(std::abs(a - b) / scale);
}
float relativeError(const Colour& a, const Colour& b) {
    return std::max({relativeError(a.r, b.r), relativeError(a.g, b.g), relativeError(a.b, b.b)});
}

/// How fast fn(wi) changes relative to its value, per radian of wi: the largest of central
/// differences along two tangent directions, over a step far below any lobe's width and far
/// above float's resolution. A step that would cross the horizon is not taken.
template <typename Fn>
double relativeSlope(const Fn& fn, const Vec3f& wi) {
    constexpr double kStep = 1e-4;
    double value = fn(wi);
    if (value == 0) return 0;
    glint::Frame frame = glint::Frame::fromNormal(wi);
    double slope = 0;
    for (const Vec3f& d : {frame.s, frame.t}) {
        Vec3f a = glint::normalize(wi + d * float(kStep)),
              b = glint::normalize(wi - d * float(kStep));
        if (!glint::sameHemisphere(a, wi) || !glint::sameHemisphere(b, wi)) continue;
        slope = std::max(slope, std::abs(fn(a) - fn(b)) / (2 * kStep * std::abs(value)));
    }
    return slope;
}

/// Two evaluations of one value from directions or microfacet normals that differ by rounding,
/// a few ulps of angle amplified by 1 / contrast (refraction's |wo + eta' wi|, 1 for reflection),
/// differ by that angle times the value's relative slope: 2^6 ulps for the arithmetic, and 2^6
/// ulps of angle times the slope, a margin of about 8 over the few ulps either amounts to.
template <typename Fn>
float roundingTolerance(const Fn& fn, const Vec3f& wi, double contrast) {
    return float(64 * FLT_EPSILON * (1 + relativeSlope(fn, wi) / contrast));
}

class LobeTest : public testing::TestWithParam<Case> {};

TEST_P(LobeTest, SampleMatchesEvalAndPdf) {
    const Case& c = GetParam();
    // sample() forms f and pdf with the microfacet normal it drew; eval() and pdf() recover the
    // normal from wo and wi, a few ulps off (roundingTolerance).
    glint::Rng rng(std::hash<std::string>{}(c.name), 2);
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        float uc = rng.uniform();
        Vec2f u{rng.uniform(), rng.uniform()};
        BsdfSample s;
        if (!c.lobe.sample(c.wo, uc, u, &s)) continue;
        ASSERT_TRUE(any(s.flags & c.lobe.flags())) << "sample " << i;
        ASSERT_EQ(s.flags & c.lobe.flags(), s.flags) << "sample " << i;
        ASSERT_GT(s.pdf, 0) << "sample " << i;
        ASSERT_TRUE(std::isfinite(s.f.r) && std::isfinite(s.f.g) && std::isfinite(s.f.b));
        if (s.isSpecular()) continue;
        Vec3f h = c.wo + s.wi * (s.isTransmission() ? s.eta : 1.f);
        double contrast = std::min(1.0, double(glint::length(h)));
        auto fOf = [&](const Vec3f& wi) { return double(luminance(c.lobe.eval(c.wo, wi))); };
        auto pdfOf = [&](const Vec3f& wi) { return double(c.lobe.pdf(c.wo, wi)); };
        float tolerance = std::max(roundingTolerance(fOf, s.wi, contrast),
                                   roundingTolerance(pdfOf, s.wi, contrast));
        Colour f = c.lobe.eval(c.wo, s.wi);
        float pdf = c.lobe.pdf(c.wo, s.wi);
        EXPECT_LE(relativeError(s.f, f), tolerance)
            << "sample " << i << ": f " << s.f.r << " " << s.f.g << " " << s.f.b << ", eval " << f.r
            << " " << f.g << " " << f.b;
        EXPECT_LE(relativeError(s.pdf, pdf), tolerance)
            << "sample " << i << ": pdf " << s.pdf << ", pdf() " << pdf;
        if (HasFailure()) return;
        ++checked;
    }
    EXPECT_GT(checked, 1000);
}

// ---- Energy -------------------------------------------------------------------------------------

struct Albedo {
    Colour mean;
    Colour sigma;  // standard error of the mean
};
Albedo monteCarloAlbedo(const Lobe& lobe, const Vec3f& wo, int samples, uint64_t seed) {
    glint::Rng rng(seed, 3);
    double sum[3] = {}, sum2[3] = {};
    for (int i = 0; i < samples; ++i) {
        float uc = rng.uniform();
        Vec2f u{rng.uniform(), rng.uniform()};
        BsdfSample s;
        if (!lobe.sample(wo, uc, u, &s)) continue;
        double w = std::abs(s.wi.z) / s.pdf;
        double v[3] = {s.f.r * w, s.f.g * w, s.f.b * w};
        for (int k = 0; k < 3; ++k) {
            sum[k] += v[k];
            sum2[k] += v[k] * v[k];
        }
    }
    Albedo a;
    float* m[3] = {&a.mean.r, &a.mean.g, &a.mean.b};
    float* e[3] = {&a.sigma.r, &a.sigma.g, &a.sigma.b};
    for (int k = 0; k < 3; ++k) {
        double mean = sum[k] / samples;
        *m[k] = float(mean);
        *e[k] = float(std::sqrt(std::max(0.0, sum2[k] / samples - mean * mean) / samples));
    }
    return a;
}

/// The integral of f(wo, wi) |cos theta_i| over the sphere, from eval() alone, in the first
/// `channels` channels.
Colour quadratureAlbedo(const Lobe& lobe, const Vec3f& wo, const std::vector<Vec3f>& peaks,
                        double width, int channels = 3) {
    Colour a;
    for (int k = 0; k < channels; ++k) {
        auto fc = [&](const Vec3f& wi) {
            Colour f = lobe.eval(wo, wi);
            return double(k == 0 ? f.r : k == 1 ? f.g : f.b) * std::abs(wi.z);
        };
        std::vector<double> bins = integrateBins(fc, peaks, width, 1e-9);
        (k == 0 ? a.r : k == 1 ? a.g : a.b) = float(std::accumulate(bins.begin(), bins.end(), 0.0));
    }
    return a;
}

TEST_P(LobeTest, AlbedoIsAtMostOne) {
    const Case& c = GetParam();
    // glTF's model itself does not conserve energy at grazing incidence (pbr.h): its diffuse term
    // is weighted by 1 - F at the half vector of wo and wi, near the normal for most wi, while
    // the specular lobe already reflects nearly everything (a white smooth dielectric reflects
    // 1.35 at 80 degrees from the normal, 1.85 at 89).
    if (c.name.rfind("pbr", 0) == 0 && std::abs(c.wo.z) < 0.5f) GTEST_SKIP();
    Albedo a = monteCarloAlbedo(c.lobe, c.wo, 100000, std::hash<std::string>{}(c.name));
    EXPECT_LE(a.mean.r, 1 + 4 * a.sigma.r);
    EXPECT_LE(a.mean.g, 1 + 4 * a.sigma.g);
    EXPECT_LE(a.mean.b, 1 + 4 * a.sigma.b);
}

INSTANTIATE_TEST_SUITE_P(Bsdf, LobeTest, testing::ValuesIn(lobeCases()), paramName);

TEST(Conductor, EnergyLossMatchesQuadrature) {
    // With a Fresnel reflectance of 1, what the lobe does not reflect is the energy that the
    // single-scattering microfacet model loses to light that would reflect again among the
    // microfacets: the Monte Carlo albedo f |cos| / pdf (which is G / G1 for VNDF sampling) and
    // the quadrature of f |cos| from eval() must agree, and the loss must grow with roughness.
    for (float r : {0.3f, 0.6f, 1.f}) {
        float alpha = glint::roughnessToAlpha(r);
        gm::MicrofacetConductor<UnitFresnel> lobe(ggx(r), {});
        double previousLoss = -1;
        for (double deg : {0.0, 45.0, 80.0}) {
            Case c = makeCase("unit", erase(lobe), deg, alpha);
            Colour quad = quadratureAlbedo(c.lobe, c.wo, c.peaks, c.width, 1);
            Albedo mc = monteCarloAlbedo(c.lobe, c.wo, 400000, 7);
            EXPECT_NEAR(mc.mean.r, quad.r, 0.005 * quad.r) << "roughness " << r << " at " << deg;
            EXPECT_LE(quad.r, 1) << "roughness " << r << " at " << deg;
            if (deg == 0) previousLoss = 1 - quad.r;
        }
        // Rougher surfaces lose more: at normal incidence, more than 1% from roughness 0.6 on.
        if (r >= 0.6f) {
            EXPECT_GT(previousLoss, 0.01) << "roughness " << r;
        }
    }
}

TEST(ThinDielectric, ReflectedAndTransmittedAddUpToTheUnitConductor) {
    // Each microfacet of a thin sheet reflects R and transmits 1 - R of the same lobe, so the
    // sheet's albedo over the sphere is that of a conductor with a Fresnel reflectance of 1.
    for (float r : {0.3f, 1.f})
        for (double deg : {30.0, 75.0, 140.0}) {
            float alpha = glint::roughnessToAlpha(r);
            Case thin = makeCase("thin", erase(gm::ThinDielectric(1.5f, ggx(r))), deg, alpha);
            Case unit = makeCase("unit", erase(gm::MicrofacetConductor<UnitFresnel>(ggx(r), {})),
                                 deg, alpha);
            float a = quadratureAlbedo(thin.lobe, thin.wo, thin.peaks, thin.width, 1).r;
            float b = quadratureAlbedo(unit.lobe, unit.wo, unit.peaks, unit.width, 1).r;
            EXPECT_NEAR(a, b, 1e-3 * b) << "roughness " << r << " at " << deg;
        }
}

Vec3f randomDirection(glint::Rng& rng);

// ---- Energy compensation ------------------------------------------------------------------------

TEST(EnergyCompensation, WhiteConductorReflectsEverything) {
    // With F = 1 the single-scattering lobe's albedo E(mu_o) and the compensation lobe's
    // 1 - E(mu_o) (from the table) add up to 1 but for the table's interpolation error in E,
    // measured at most 1e-3 at these mu and roughnesses (6.5e-3 at worst, at mu 0.016 and
    // roughness 0.11, where E dips steeply near grazing). The albedo is from eval() by quadrature
    // (1e-4 relative), and by Monte Carlo through sample() (4 sigma besides).
    for (float r : {0.1f, 0.3f, 0.6f, 1.f}) {
        gm::MicrofacetConductor<UnitFresnel> lobe(ggx(r), {}, true);
        ASSERT_TRUE(lobe.compensation().active()) << r;
        for (double mu : {0.1, 0.3, 0.6, 1.0}) {
            double deg = std::acos(mu) * 180 / kPi;
            Case c = makeCase("unit_ms", erase(lobe), deg, glint::roughnessToAlpha(r));
            Albedo mc = monteCarloAlbedo(c.lobe, c.wo, 200000, 11);
            EXPECT_NEAR(mc.mean.r, 1, 1e-3 + 4 * mc.sigma.r) << "roughness " << r << " mu " << mu;
            if (r < 0.3f) continue;  // quadrature of a lobe this narrow takes seconds
            Colour quad = quadratureAlbedo(c.lobe, c.wo, c.peaks, c.width, 1);
            EXPECT_NEAR(quad.r, 1, 1.2e-3) << "roughness " << r << " mu " << mu;
        }
    }
}

TEST(EnergyCompensation, TableMatchesTheLobesQuadrature) {
    // The tabulated E is the albedo of the white single-scattering lobe's eval(), integrated
    // over wi here independently of the table's quadrature over visible normals.
    const gm::GgxAlbedoTable& table = gm::GgxAlbedoTable::get();
    for (float r : {0.3f, 0.45f, 0.6f, 1.f}) {
        gm::MicrofacetConductor<UnitFresnel> lobe(ggx(r), {});
        gm::GgxAlbedoTable::Row row = table.rowOf(r);
        for (double mu : {0.2, 0.5, 0.9}) {
            Case c = makeCase("unit", erase(lobe), std::acos(mu) * 180 / kPi,
                              glint::roughnessToAlpha(r));
            float quad = quadratureAlbedo(c.lobe, c.wo, c.peaks, c.width, 1).r;
            EXPECT_NEAR(table.E(row, float(mu)), quad, 1e-3) << "roughness " << r << " mu " << mu;
        }
    }
}

TEST(EnergyCompensation, GoldGetsKullaContysFresnelFactor) {
    // A coloured conductor's compensation lobe is the white one times Favg^2 Eavg / (1 - Favg
    // (1 - Eavg)): its albedo at wo, the compensated lobe's less the plain one's, is that times
    // 1 - E(mu_o). Favg and Eavg here come from quadratures of their own: Favg of gold's complex
    // Fresnel by 4096 midpoints, Eavg from the white lobe's albedo on 48 Simpson panels in mu.
    double fAvg[3] = {};
    constexpr int kMid = 4096;
    for (int i = 0; i < kMid; ++i) {
        float mu = (float(i) + 0.5f) / kMid;
        Colour f = kGold(mu);
        fAvg[0] += 2.0 * f.r * mu / kMid;
        fAvg[1] += 2.0 * f.g * mu / kMid;
        fAvg[2] += 2.0 * f.b * mu / kMid;
    }
    Colour simpson = gm::hemisphericalAverage(kGold);
    EXPECT_NEAR(simpson.r, fAvg[0], 1e-5);
    EXPECT_NEAR(simpson.b, fAvg[2], 1e-5);
    const float r = 0.8f;
    glint::TrowbridgeReitz d = ggx(r);
    constexpr int kPanels = 48;
    double eAvg = 0;
    for (int i = 0; i <= 2 * kPanels; ++i) {
        double mu = double(i) / (2 * kPanels);
        double w = (i == 0 || i == 2 * kPanels) ? 1 : (i % 2 == 1 ? 4 : 2);
        eAvg += 2 * w * mu * gm::whiteGgxAlbedo(d, float(mu), 256) / (6 * kPanels);
    }
    gm::Conductor plain(d, kGold), compensated(d, kGold, true);
    const gm::GgxAlbedoTable& table = gm::GgxAlbedoTable::get();
    for (int k = 0; k < 3; ++k) {
        double tint = fAvg[k] * fAvg[k] * eAvg / (1 - fAvg[k] * (1 - eAvg));
        const Colour& t = compensated.compensation().tint();
        EXPECT_NEAR(k == 0 ? t.r : k == 1 ? t.g : t.b, tint, 2e-3 * tint) << "channel " << k;
    }
    for (double mu : {0.25, 0.7}) {
        Vec3f wo = woAt(std::acos(mu) * 180 / kPi);
        Case c =
            makeCase("gold", erase(plain), std::acos(mu) * 180 / kPi, glint::roughnessToAlpha(r));
        Colour single = quadratureAlbedo(erase(plain), wo, c.peaks, c.width);
        Colour both = quadratureAlbedo(erase(compensated), wo, c.peaks, c.width);
        double lost = 1 - table.E(table.rowOf(r), float(mu));
        for (int k = 0; k < 3; ++k) {
            double tint = fAvg[k] * fAvg[k] * eAvg / (1 - fAvg[k] * (1 - eAvg));
            double added = k == 0   ? both.r - single.r
                           : k == 1 ? both.g - single.g
                                    : both.b - single.b;
            EXPECT_NEAR(added, tint * lost, 2e-3 * tint * lost + 1e-5)
                << "mu " << mu << " channel " << k;
        }
    }
}

TEST(EnergyCompensation, PbrWhiteMetalReflectsEverythingAndTheDielectricIsUnchanged) {
    // pbr's metal part is the unit-Fresnel conductor for a white base: compensated, it reflects
    // all; its dielectric part (metallic 0) is the specification's with or without the option.
    for (float r : {0.3f, 1.f}) {
        gm::Pbr metal({Colour(1), 1, r, 1.5f, 0, 1, {1, 1, 1}, true});
        for (double deg : {0.0, 60.0}) {
            Albedo mc = monteCarloAlbedo(erase(metal), woAt(deg), 200000, 13);
            EXPECT_NEAR(mc.mean.g, 1, 1e-3 + 4 * mc.sigma.g) << "roughness " << r << " at " << deg;
        }
    }
    gm::Pbr plastic({kTint, 0, 0.7f, 1.5f, 0}),
        compensated({kTint, 0, 0.7f, 1.5f, 0, 1, {1, 1, 1}, true});
    glint::Rng rng(9, 9);
    for (int i = 0; i < 1000; ++i) {
        Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
        EXPECT_EQ(plastic.eval(wo, wi), compensated.eval(wo, wi));
        EXPECT_EQ(plastic.pdf(wo, wi), compensated.pdf(wo, wi));
    }
}

TEST(Lambert, AlbedoIsTheReflectance) {
    gm::Lambert lambert(kTint);
    for (double deg : {0.0, 60.0, 89.0, 100.0, 180.0}) {
        Vec3f wo = woAt(deg);
        Colour quad = quadratureAlbedo(erase(lambert), wo, {}, 1);
        EXPECT_NEAR(quad.r, kTint.r, 1e-4) << deg;
        EXPECT_NEAR(quad.g, kTint.g, 1e-4) << deg;
        EXPECT_NEAR(quad.b, kTint.b, 1e-4) << deg;
        // Cosine-weighted sampling: every sample's weight f |cos| / pdf is the reflectance.
        glint::Rng rng(1, 4);
        for (int i = 0; i < 1000; ++i) {
            BsdfSample s;
            if (!lambert.sample(wo, rng.uniform(), {rng.uniform(), rng.uniform()}, &s)) continue;
            EXPECT_TRUE(glint::sameHemisphere(wo, s.wi));
            Colour w = s.f * (std::abs(s.wi.z) / s.pdf);
            EXPECT_NEAR(w.r, kTint.r, 4 * FLT_EPSILON) << deg;
            EXPECT_NEAR(w.b, kTint.b, 4 * FLT_EPSILON) << deg;
        }
    }
}

// ---- Reciprocity --------------------------------------------------------------------------------

// Random unit direction, uniform on the sphere.
Vec3f randomDirection(glint::Rng& rng) {
    double z = 1 - 2 * double(rng.uniform()), phi = 2 * kPi * rng.uniform();
    double r = std::sqrt(std::max(0.0, 1 - z * z));
    return {float(r * std::cos(phi)), float(r * std::sin(phi)), float(z)};
}

TEST(Bsdf, ReflectionIsReciprocal) {
    struct Named {
        const char* name;
        Lobe lobe;
        bool transmissionToo;  // the lobe's transmission is reciprocal as well
    };
    const Named lobes[] = {
        {"lambert", erase(gm::Lambert(kTint)), false},
        {"conductor_r30", erase(gm::Conductor(ggx(0.3f), kGold)), false},
        {"conductor_r100", erase(gm::Conductor(ggx(1), kGold)), false},
        {"conductor_anisotropic", erase(gm::Conductor(glint::TrowbridgeReitz(0.05f, 0.4f), kGold)),
         false},
        {"dielectric_r30", erase(gm::Dielectric(1.5f, ggx(0.3f))), false},
        {"thin_dielectric_r50", erase(gm::ThinDielectric(1.5f, ggx(0.5f))), true},
        {"pbr_plastic", erase(gm::Pbr({kTint, 0, 0.5f, 1.5f, 0})), false},
        {"pbr_transmissive", erase(gm::Pbr({kTint, 0.3f, 0.4f, 1.5f, 0.6f})), true},
        {"conductor_ms_r60", erase(gm::Conductor(ggx(0.6f), kGold, true)), false},
        {"pbr_half_metal_ms", erase(gm::Pbr({kTint, 0.5f, 0.7f, 1.5f, 0.3f, 1, {1, 1, 1}, true})),
         true},
        {"pbr_coated", erase(gm::CoatedPbr(coated({kTint, 0, 0.5f, 1.5f, 0}, 0.7f, 0.3f))), false},
        {"pbr_coated_transmissive",
         erase(gm::CoatedPbr(coated({kTint, 0.3f, 0.4f, 1.5f, 0.6f}, 1, 0.5f))), true},
    };
    glint::Rng rng(5, 5);
    for (const Named& l : lobes)
        for (int i = 0; i < 20000; ++i) {
            Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
            if (!glint::sameHemisphere(wo, wi) && !l.transmissionToo) wi = gm::mirrorZ(wi);
            Colour a = l.lobe.eval(wo, wi), b = l.lobe.eval(wi, wo);
            // Swapping the two changes nothing but roundings: the Fresnel term at wo.wm or at
            // wi.wm, equal but for them, whose slope near the critical angle is steep.
            auto forward = [&](const Vec3f& w) { return double(luminance(l.lobe.eval(wo, w))); };
            auto reverse = [&](const Vec3f& w) { return double(luminance(l.lobe.eval(w, wo))); };
            ASSERT_LE(relativeError(a, b), std::max(roundingTolerance(forward, wi, 1),
                                                    roundingTolerance(reverse, wi, 1)))
                << l.name << ": wo " << wo.x << " " << wo.y << " " << wo.z << ", wi " << wi.x << " "
                << wi.y << " " << wi.z << ": " << a.r << " vs " << b.r;
        }
}

TEST(Dielectric, TransmissionScalesByTheSquaredIndexWhenReversed) {
    // Without pbrt-v4's 1 / eta'^2 (dielectric.h), f(wo, wi) = eta'^2 f(wi, wo), eta' the
    // relative index of wo -> wi: the generalised half vector and the Fresnel transmittance are
    // the same both ways, and the Jacobian's denominator (wi.wm + wo.wm / eta')^2 is eta'^2
    // times smaller reversed.
    for (float r : {0.3f, 1.f}) {
        gm::Dielectric lobe(1.5f, ggx(r));
        glint::Rng rng(6, 6);
        int nonZero = 0;
        for (int i = 0; i < 20000; ++i) {
            Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
            if (glint::sameHemisphere(wo, wi)) wi = gm::mirrorZ(wi);
            float etap = wo.z > 0 ? 1.5f : 1 / 1.5f;
            float forward = lobe.eval(wo, wi).r, backward = lobe.eval(wi, wo).r;
            // The two directions' generalised half vectors, wo + eta' wi and wi + wo / eta',
            // differ by rounding amplified by 1 / |wo + eta' wi| (roundingTolerance). And the
            // two Fresnel transmittances are evaluated from either side of the boundary: from
            // inside near the critical angle, where the outside cosine is near 0, the inside
            // one's rounding moves T by its relative slope in the cosine, which is steep there.
            auto fOf = [&](const Vec3f& w) { return double(lobe.eval(wo, w).r); };
            double contrast = std::min(1.0, double(glint::length(wo + wi * etap)));
            Vec3f wm = glint::faceForward(glint::normalize(wo + wi * etap), Vec3f{0, 0, 1});
            double fresnelSlope = 0;
            bool atTheCriticalAngle = false;
            for (double cosine : {glint::dot(wo, wm), glint::dot(wi, wm)}) {
                auto T = [](double c) {
                    return 1.0 - gm::fresnelDielectricTwoSided(float(c), 1.5f);
                };
                double step = std::abs(cosine) * 1e-3;
                if (T(cosine - step) == 0 || T(cosine + step) == 0) atTheCriticalAngle = true;
                if (T(cosine) > 0)
                    fresnelSlope =
                        std::max(fresnelSlope, std::abs(T(cosine + step) - T(cosine - step)) /
                                                   (2 * step * T(cosine)));
            }
            // There, rounding decides between transmission and total internal reflection.
            if (atTheCriticalAngle) continue;
            float tolerance =
                roundingTolerance(fOf, wi, contrast) + float(64 * FLT_EPSILON * fresnelSlope);
            ASSERT_LE(relativeError(forward, etap * etap * backward), tolerance)
                << "roughness " << r << ": " << forward << " vs " << etap * etap * backward;
            nonZero += forward > 0;
        }
        EXPECT_GT(nonZero, 3000) << "roughness " << r;
    }
}

// ---- Closed forms -------------------------------------------------------------------------------

TEST(Dielectric, SmoothFractionsAreFresnelsAtFortyFiveDegrees) {
    // Glass, ior 1.5, at 45 degrees: R = 0.050240 (see the shading tests' closed form); the
    // refracted ray leaves at asin(sin 45 / 1.5).
    gm::Dielectric glass(1.5f, glint::TrowbridgeReitz(0));
    Vec3f wo = sphericalDirection(kPi / 4, 0.3);
    BsdfSample s;
    ASSERT_TRUE(glass.sample(wo, 0, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection);
    EXPECT_NEAR(s.f.r * std::abs(s.wi.z), 0.050240, 1e-6);
    EXPECT_NEAR(s.pdf, 0.050240, 1e-6);
    EXPECT_NEAR(s.wi.x, -wo.x, FLT_EPSILON);
    EXPECT_NEAR(s.wi.z, wo.z, FLT_EPSILON);
    ASSERT_TRUE(glass.sample(wo, 0.999f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, BsdfFlags::SpecularTransmission);
    EXPECT_NEAR(s.f.r * std::abs(s.wi.z), 1 - 0.050240, 1e-6);
    EXPECT_NEAR(s.pdf, 1 - 0.050240, 1e-6);
    EXPECT_FLOAT_EQ(s.eta, 1.5f);
    double sinT = std::sin(kPi / 4) / 1.5;
    EXPECT_NEAR(s.wi.z, -std::sqrt(1 - sinT * sinT), 4 * FLT_EPSILON);
    // The refracted ray stays in the plane of incidence, on the far side of the normal.
    EXPECT_NEAR(std::atan2(s.wi.y, s.wi.x), 0.3 - kPi, 4 * FLT_EPSILON);
    // A delta lobe has no density for eval() and pdf() to report.
    EXPECT_TRUE(glass.eval(wo, s.wi).isBlack());
    EXPECT_EQ(glass.pdf(wo, s.wi), 0);
}

TEST(Dielectric, SmoothTotalInternalReflectionBeyondTheCriticalAngle) {
    gm::Dielectric glass(1.5f, glint::TrowbridgeReitz(0));
    // From inside at 30 degrees (the critical angle is asin(1 / 1.5) = 41.81): both lobes, with
    // the Fresnel reflectance of the way out, and eta' = 1 / 1.5.
    Vec3f inside = sphericalDirection(kPi - kPi / 6, 1.1);
    float R = glint::fresnelDielectric(float(std::cos(kPi / 6)), 1 / 1.5f);
    BsdfSample s;
    ASSERT_TRUE(glass.sample(inside, 0.999f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, BsdfFlags::SpecularTransmission);
    EXPECT_GT(s.wi.z, 0);
    EXPECT_NEAR(s.f.r * s.wi.z, 1 - R, 1e-6);
    EXPECT_FLOAT_EQ(s.eta, 1 / 1.5f);
    ASSERT_TRUE(glass.sample(inside, 0, {0.5f, 0.5f}, &s));
    EXPECT_NEAR(s.f.r * -s.wi.z, R, 1e-6);
    // At 45 and 60 degrees from inside, every sample reflects, all of it.
    for (double deg : {45.0, 60.0}) {
        Vec3f wo = sphericalDirection(kPi - deg * kPi / 180, 1.1);
        for (float uc : {0.f, 0.5f, 0.999f}) {
            ASSERT_TRUE(glass.sample(wo, uc, {0.5f, 0.5f}, &s)) << deg;
            EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection) << deg;
            EXPECT_NEAR(s.wi.z, wo.z, FLT_EPSILON) << deg;
            EXPECT_NEAR(s.f.r * std::abs(s.wi.z), 1, 1e-6) << deg;
            EXPECT_EQ(s.pdf, 1) << deg;
        }
    }
}

TEST(ThinDielectric, SmoothSheetReflectsTheSumOfItsInternalBounces) {
    // Two boundaries of reflectance r: R = r + (1 - r)^2 (r + r^3 + ...) = 2 r / (1 + r); at
    // normal incidence on glass r = 0.04 and R = 0.076923 = 1 / 13; transmission straight through.
    gm::ThinDielectric sheet(1.5f, glint::TrowbridgeReitz(0));
    for (double deg : {0.0, 45.0, 150.0}) {
        Vec3f wo = woAt(deg);
        double r = glint::fresnelDielectric(std::abs(wo.z), 1.5f), R = 2 * r / (1 + r);
        if (deg == 0) {
            EXPECT_NEAR(R, 1.0 / 13, 1e-6);
        }
        BsdfSample s;
        ASSERT_TRUE(sheet.sample(wo, 0, {0.5f, 0.5f}, &s));
        EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection);
        EXPECT_NEAR(s.f.r * std::abs(s.wi.z), R, 1e-6) << deg;
        EXPECT_NEAR(s.wi.z, wo.z, FLT_EPSILON) << deg;
        ASSERT_TRUE(sheet.sample(wo, 0.999f, {0.5f, 0.5f}, &s));
        EXPECT_EQ(s.flags, BsdfFlags::SpecularTransmission);
        EXPECT_NEAR(s.f.r * std::abs(s.wi.z), 1 - R, 1e-6) << deg;
        EXPECT_EQ(s.wi, -wo) << deg;
        EXPECT_EQ(s.eta, 1) << deg;
    }
}

TEST(Conductor, SmoothAtNormalIncidenceReflectsTheIndexContrast) {
    // ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2) per channel, in the mirror direction.
    gm::Conductor gold(glint::TrowbridgeReitz(0), kGold);
    for (Vec3f wo : {Vec3f{0, 0, 1}, Vec3f{0, 0, -1}}) {
        BsdfSample s;
        ASSERT_TRUE(gold.sample(wo, 0.5f, {0.5f, 0.5f}, &s));
        EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection);
        EXPECT_EQ(s.wi, wo);
        EXPECT_EQ(s.pdf, 1);
        auto expected = [](double n, double k) {
            return ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
        };
        EXPECT_NEAR(s.f.r, expected(kGold.eta.r, kGold.k.r), 1e-6);
        EXPECT_NEAR(s.f.g, expected(kGold.eta.g, kGold.k.g), 1e-6);
        EXPECT_NEAR(s.f.b, expected(kGold.eta.b, kGold.k.b), 1e-6);
    }
}

TEST(Pbr, WhiteMetalIsTheUnitFresnelConductor) {
    // base colour 1, metallic 1: Schlick's F with f0 = 1 is 1 at every angle, and nothing is
    // diffuse, so f is the microfacet lobe alone.
    gm::Pbr metal({Colour(1), 1, 0.4f, 1.5f, 0});
    gm::MicrofacetConductor<UnitFresnel> unit(ggx(0.4f), {});
    glint::Rng rng(8, 8);
    for (int i = 0; i < 10000; ++i) {
        Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
        ASSERT_LE(relativeError(metal.eval(wo, wi), unit.eval(wo, wi)), 4 * FLT_EPSILON);
        ASSERT_LE(relativeError(metal.pdf(wo, wi), unit.pdf(wo, wi)), 4 * FLT_EPSILON);
    }
}

TEST(Pbr, SmoothLobesAreSchlicksFresnel) {
    // Smooth: the specular lobe is a mirror reflecting Schlick's F(f0) at cos theta_o, with
    // f0 = mix(0.04, base, metallic); transmission is straight through and carries the rest of
    // the dielectric part, tinted by the base colour.
    gm::PbrParameters p{kTint, 0.25f, 0, 1.5f, 0.5f};
    gm::Pbr pbr(p);
    Vec3f wo = woAt(50);
    float c = wo.z;
    Colour f0 = Colour(0.04f * 0.75f) + kTint * 0.25f;
    BsdfSample s;
    ASSERT_TRUE(pbr.sample(wo, 0, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection);
    Colour F = glint::fresnelSchlick(c, f0);
    EXPECT_NEAR(s.f.g * c, F.g, 1e-6);
    EXPECT_NEAR(F.g, f0.g + (1 - f0.g) * std::pow(1 - c, 5), 1e-6);
    ASSERT_TRUE(pbr.sample(wo, 0.9999f, {0.5f, 0.5f}, &s));
    EXPECT_EQ(s.flags, BsdfFlags::SpecularTransmission);
    EXPECT_EQ(s.wi, -wo);
    double Fd = 0.04 + 0.96 * std::pow(1 - c, 5);
    EXPECT_NEAR(s.f.r * c, 0.75 * 0.5 * kTint.r * (1 - Fd), 1e-6);
}

// glTF 2.0's metallic-roughness BRDF as the specification writes it (Appendix B, with the
// height-correlated visibility of the Khronos sample viewer's V_GGX), in double: D in the form
// alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2) rather than pbr.h's, V for G / (4 N.L N.V), and
// thin-walled transmission as the specular lobe at L mirrored through the surface. wo above.
Colour gltfReference(const gm::PbrParameters& p, const Vec3f& wo, const Vec3f& wi) {
    double a2 = std::pow(double(p.roughness), 4);
    bool transmit = wi.z < 0;
    Vec3f l = transmit ? gm::mirrorZ(wi) : wi;
    double hx = double(wo.x) + l.x, hy = double(wo.y) + l.y, hz = double(wo.z) + l.z;
    double hl = std::sqrt(hx * hx + hy * hy + hz * hz);
    double nh = hz / hl, vh = (double(wo.x) * hx + double(wo.y) * hy + double(wo.z) * hz) / hl;
    double nl = l.z, nv = wo.z;
    double d = a2 / (kPi * std::pow(nh * nh * (a2 - 1) + 1, 2));
    double v =
        0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
    double specular = v * d;
    double f0 = std::pow((p.ior - 1.0) / (p.ior + 1), 2);
    double schlick = std::pow(1 - std::abs(vh), 5);
    // KHR_materials_specular: f0 tinted and scaled, f90 scaled; the base loses max(F).
    const double tint[3] = {p.specularColour.r, p.specularColour.g, p.specularColour.b};
    double fdc[3], fdMax = 0;
    for (int k = 0; k < 3; ++k) {
        double f0k = std::min(f0 * tint[k], 1.0) * p.specular;
        fdc[k] = f0k + (p.specular - f0k) * schlick;
        fdMax = std::max(fdMax, fdc[k]);
    }
    Colour out;
    for (int k = 0; k < 3; ++k) {
        double fd = fdc[k];
        double base = k == 0 ? p.baseColour.r : k == 1 ? p.baseColour.g : p.baseColour.b;
        double fm = base + (1 - base) * schlick;
        double value;
        if (transmit) {
            value = (1 - p.metallic) * (1 - fdMax) * p.transmission * base * specular;
        } else {
            double dielectric = (1 - fdMax) * (1 - p.transmission) * base / kPi + fd * specular;
            value = (1 - p.metallic) * dielectric + p.metallic * fm * specular;
        }
        (k == 0 ? out.r : k == 1 ? out.g : out.b) = float(value);
    }
    return out;
}

TEST(Pbr, EvalIsTheSpecificationsFormula) {
    const gm::PbrParameters params[] = {
        {kTint, 0, 0.5f, 1.5f, 0},
        {kTint, 1, 0.3f, 1.5f, 0},
        {kTint, 0.4f, 0.7f, 1.8f, 0.6f},
        {kTint, 0.3f, 0.6f, 1.5f, 0.2f, 0.5f, {1, 0.5f, 2}},
        {kTint, 0, 0.5f, 1.5f, 0, 0, {1, 1, 1}},
    };
    glint::Rng rng(11, 11);
    for (const gm::PbrParameters& p : params) {
        gm::Pbr pbr(p);
        for (int i = 0; i < 10000; ++i) {
            Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
            if (wo.z < 0) wo = gm::mirrorZ(wo);
            if (p.transmission == 0 && wi.z < 0) wi = gm::mirrorZ(wi);
            Colour f = pbr.eval(wo, wi), reference = gltfReference(p, wo, wi);
            // Float against double: D's relative slope in the normal's angle is at most
            // 2 / alpha, and the half vector of nearly opposite wo and wi is ill-conditioned.
            Vec3f l = wi.z < 0 ? gm::mirrorZ(wi) : wi;
            double contrast = std::min(1.0, double(glint::length(wo + l)));
            double alpha = double(p.roughness) * p.roughness;
            float tolerance = float(256 * FLT_EPSILON * (1 + 2 / alpha) / contrast);
            ASSERT_LE(relativeError(f, reference), tolerance)
                << "metallic " << p.metallic << ": " << f.r << " " << f.g << " " << f.b << " vs "
                << reference.r << " " << reference.g << " " << reference.b;
            // Two-sided: the same seen from below.
            ASSERT_EQ(pbr.eval(gm::mirrorZ(wo), gm::mirrorZ(wi)), f);
        }
    }
}

// ---- The microfacet distribution and Fresnel ----------------------------------------------------

// ---- KHR_materials_clearcoat -------------------------------------------------------------------

TEST(Clearcoat, NoCoatIsTheBaseExactly) {
    // clearcoat 0 leaves the base's f, pdf and samples as they are, bit for bit.
    glint::Rng rng(9, 6);
    for (const PbrCase& pc : coatedCases()) {
        gm::PbrParameters p = pc.p;
        p.clearcoat = 0;
        gm::Pbr base(p);
        gm::CoatedPbr coatedLobe(p);
        EXPECT_EQ(coatedLobe.flags(), base.flags()) << pc.name;
        for (int i = 0; i < 2000; ++i) {
            Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
            ASSERT_EQ(coatedLobe.eval(wo, wi), base.eval(wo, wi)) << pc.name;
            ASSERT_EQ(coatedLobe.pdf(wo, wi), base.pdf(wo, wi)) << pc.name;
            float uc = rng.uniform();
            Vec2f u{rng.uniform(), rng.uniform()};
            BsdfSample a, b;
            bool okA = coatedLobe.sample(wo, uc, u, &a), okB = base.sample(wo, uc, u, &b);
            ASSERT_EQ(okA, okB) << pc.name;
            if (!okA) continue;
            ASSERT_EQ(a.f, b.f) << pc.name;
            ASSERT_EQ(a.pdf, b.pdf) << pc.name;
            ASSERT_EQ(a.wi, b.wi) << pc.name;
            ASSERT_EQ(a.flags, b.flags) << pc.name;
        }
    }
}

// A base that reflects nothing: black, dielectric, with KHR_materials_specular's factor 0.
gm::PbrParameters blackBase(float clearcoat, float clearcoatRoughness) {
    gm::PbrParameters p{Colour(0), 0, 0.5f, 1.5f, 0, 0};
    return coated(p, clearcoat, clearcoatRoughness);
}

TEST(Clearcoat, SmoothCoatOnABlackBaseReflectsItsFresnelReflectance) {
    // All that is reflected is the coat's mirror, clearcoat F(cos theta_o) with Schlick's F of
    // ior 1.5: 0.04 head-on. Every sample picks the coat (the base's weight is 0), so the
    // estimate has no variance and agrees to float rounding.
    EXPECT_NEAR(gm::CoatedPbr::kCoatF0, 0.04f, FLT_EPSILON);
    for (float clearcoat : {1.f, 0.5f})
        for (double deg : {0.0, 60.0, 120.0}) {
            gm::CoatedPbr lobe(blackBase(clearcoat, 0));
            Vec3f wo = woAt(deg);
            double m = 1 - std::abs(double(wo.z));
            double expected = clearcoat * (0.04 + 0.96 * m * m * m * m * m);
            Albedo a = monteCarloAlbedo(erase(lobe), wo, 1000, 3);
            EXPECT_NEAR(a.mean.r, expected, 16 * FLT_EPSILON * expected)
                << "clearcoat " << clearcoat << " at " << deg;
            EXPECT_EQ(a.mean.r, a.mean.b);
            BsdfSample s;
            ASSERT_TRUE(lobe.sample(wo, 0.5f, {0.5f, 0.5f}, &s));
            EXPECT_EQ(s.flags, BsdfFlags::SpecularReflection);
            EXPECT_NEAR(s.wi.z, wo.z, FLT_EPSILON);
        }
}

// Schlick's Fresnel of ior 1.5, the coat's, as a conductor's Fresnel term.
struct CoatFresnel {
    Colour operator()(float cosTheta) const {
        double m = 1 - std::abs(double(cosTheta));
        return Colour(float(0.04 + 0.96 * m * m * m * m * m));
    }
};

TEST(Clearcoat, RoughCoatOnABlackBaseIsAConductorOfTheCoatsFresnel) {
    // Over a base that reflects nothing the coat's lobe is all there is: clearcoat times GGX
    // with Schlick's F at the microfacet normal, which is the conductor lobe with that Fresnel
    // term (conductor.h, which shares no code with clearcoat.h but the distribution).
    glint::Rng rng(10, 7);
    for (float r : {0.3f, 0.7f})
        for (float clearcoat : {1.f, 0.25f}) {
            gm::CoatedPbr lobe(blackBase(clearcoat, r));
            gm::MicrofacetConductor<CoatFresnel> reference(ggx(r), {});
            for (int i = 0; i < 5000; ++i) {
                Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
                if (!glint::sameHemisphere(wo, wi)) wi = gm::mirrorZ(wi);
                Colour a = lobe.eval(wo, wi), b = reference.eval(wo, wi) * clearcoat;
                auto fOf = [&](const Vec3f& w) { return double(luminance(lobe.eval(wo, w))); };
                ASSERT_LE(relativeError(a, b), roundingTolerance(fOf, wi, 1))
                    << "roughness " << r << ", clearcoat " << clearcoat << ": " << a.r << " vs "
                    << b.r;
            }
        }
}

TEST(Clearcoat, SmoothCoatOverWhiteLambertTakesItsFresnelOffTheBase) {
    // A white Lambert base (specular 0) under a smooth coat, seen head-on: the coat mirrors
    // F(1) = 0.04 and the base reflects (1 - F(wo.h)) / pi over the hemisphere, h the half
    // vector, at theta / 2 from the normal for wi at theta: 1D quadrature of that, by Simpson.
    gm::CoatedPbr lobe(coated({Colour(1), 0, 0.5f, 1.5f, 0, 0}, 1, 0));
    auto fresnel = [](double c) { return 0.04 + 0.96 * std::pow(1 - c, 5); };
    constexpr int kSteps = 2000;
    double base = 0;
    for (int i = 0; i <= kSteps; ++i) {
        double theta = kPi / 2 * i / kSteps, w = (i == 0 || i == kSteps) ? 1 : i % 2 ? 4 : 2;
        // (1 - F) / pi cos sin dtheta dphi, over phi: 2 (1 - F) cos sin.
        base += w * 2 * (1 - fresnel(std::cos(theta / 2))) * std::cos(theta) * std::sin(theta);
    }
    base *= kPi / 2 / kSteps / 3;
    Albedo a = monteCarloAlbedo(erase(lobe), {0, 0, 1}, 200000, 13);
    EXPECT_NEAR(a.mean.r, 0.04 + base, 4 * a.sigma.r);
}

TEST(Clearcoat, EmissionIsDimmedByTheCoatsFresnelAtTheView) {
    gm::CoatedPbr lobe(blackBase(0.5f, 0.2f));
    EXPECT_FLOAT_EQ(lobe.emissionWeight({0, 0, 1}), 1 - 0.5f * 0.04f);
    Vec3f wo = woAt(60);
    EXPECT_FLOAT_EQ(lobe.emissionWeight(wo), float(1 - 0.5 * (0.04 + 0.96 * std::pow(0.5, 5))));
    EXPECT_EQ(gm::CoatedPbr(blackBase(0, 0)).emissionWeight(wo), 1);
}

TEST(Clearcoat, MappedBaseReflectsWithTheCosineOfItsOwnNormal) {
    // A white Lambert base (no coat, specular 0) on a tilted normal nb: what it reflects,
    // f |cos theta_i| with the cosine in the shading frame, is max(wi.nb, 0) / pi, Lambert's
    // cosine law about its own normal, and nothing across the shading plane (no leak into the
    // surface where wi is above the base's plane but below the shading plane).
    gm::CoatedPbr lobe(coated({Colour(1), 0, 0.5f, 1.5f, 0, 0}, 0, 0));
    lobe.setNormals(kBaseNormal, {0, 0, 1});
    glint::Rng rng(12, 8);
    int leaks = 0;
    for (int i = 0; i < 5000; ++i) {
        Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
        if (glint::dot(wo, kBaseNormal) <= 0 || wo.z <= 0) continue;
        double cosB = glint::dot(wi, kBaseNormal);
        double expected = wi.z > 0 ? std::max(0.0, cosB) / kPi : 0;
        double got = double(lobe.eval(wo, wi).r) * std::abs(wi.z);
        ASSERT_NEAR(got, expected, 8 * FLT_EPSILON * (1 / kPi))
            << wi.x << " " << wi.y << " " << wi.z;
        if (wi.z < 0 && cosB > 0) {
            ++leaks;
            EXPECT_EQ(lobe.pdf(wo, wi), 0);
        }
    }
    EXPECT_GT(leaks, 0);
}

TEST(Clearcoat, MappedCoatMirrorsAboutItsOwnNormal) {
    // A smooth coat on a tilted normal reflects wo about that normal, and its f |cos theta_i|
    // in the shading frame is clearcoat F(wo.n), whatever the base's normal.
    gm::CoatedPbr lobe(blackBase(1, 0));
    lobe.setNormals(kBaseNormal, kCoatNormal);
    Vec3f wo = woAt(30);
    BsdfSample s;
    ASSERT_TRUE(lobe.sample(wo, 0.5f, {0.5f, 0.5f}, &s));
    Vec3f expected = glint::reflect(wo, kCoatNormal);
    EXPECT_LT(angleBetween(s.wi, expected), 1e-5);
    double m = 1 - double(glint::dot(wo, kCoatNormal));
    EXPECT_NEAR(s.f.r * std::abs(s.wi.z) / s.pdf, 0.04 + 0.96 * std::pow(m, 5), 1e-6);
}

TEST(TrowbridgeReitz, NormalsProjectOntoTheSurface) {
    // The projected areas of the microfacets add up to the surface's: the integral of
    // D(wm) cos theta_m is 1.
    for (glint::TrowbridgeReitz d : {glint::TrowbridgeReitz(0.0025f), glint::TrowbridgeReitz(0.09f),
                                     glint::TrowbridgeReitz(0.5f), glint::TrowbridgeReitz(1),
                                     glint::TrowbridgeReitz(0.05f, 0.4f)}) {
        auto dc = [&](const Vec3f& wm) { return double(d.D(wm)) * std::max(0.f, wm.z); };
        double width = std::min(d.alphaX(), d.alphaY()) / 2.0;
        std::vector<double> bins = integrateBins(dc, {{0, 0, 1}}, width, 1e-9);
        EXPECT_NEAR(std::accumulate(bins.begin(), bins.end(), 0.0), 1, 1e-4)
            << d.alphaX() << " x " << d.alphaY();
    }
}

TEST(TrowbridgeReitz, VisibleNormalsIntegrateToOne) {
    // The projected areas seen from w add up to the surface's seen from w (Smith's masking is
    // consistent with D): D(w, wm) integrates to 1, from either side.
    for (glint::TrowbridgeReitz d : {glint::TrowbridgeReitz(0.09f), glint::TrowbridgeReitz(1),
                                     glint::TrowbridgeReitz(0.05f, 0.4f)})
        for (double deg : {0.0, 40.0, 80.0, 89.0, 120.0}) {
            Vec3f w = woAt(deg);
            auto vndf = [&](const Vec3f& wm) { return double(d.D(w, wm)); };
            double width = std::min(d.alphaX(), d.alphaY()) / 2.0;
            std::vector<double> bins = integrateBins(vndf, {{0, 0, 1}}, width, 1e-9);
            EXPECT_NEAR(std::accumulate(bins.begin(), bins.end(), 0.0), 1, 1e-4)
                << d.alphaX() << " x " << d.alphaY() << " at " << deg;
        }
}

TEST(TrowbridgeReitz, SmithTermsMatchLambda) {
    // Lambda of the isotropic distribution in closed form (Walter et al. 2007), in double; G1
    // and the height-correlated G from it.
    glint::Rng rng(9, 9);
    for (float alpha : {0.01f, 0.2f, 1.f, 3.f}) {
        glint::TrowbridgeReitz d(alpha);
        for (int i = 0; i < 2000; ++i) {
            Vec3f wo = randomDirection(rng), wi = randomDirection(rng);
            auto lambda = [&](const Vec3f& w) {
                double cos2 = double(w.z) * w.z, tan2 = (1 - cos2) / cos2;
                return (std::sqrt(1 + double(alpha) * alpha * tan2) - 1) / 2;
            };
            double lo = lambda(wo), li = lambda(wi);
            ASSERT_LE(relativeError(d.Lambda(wo), lo), 16 * FLT_EPSILON) << alpha;
            ASSERT_LE(relativeError(d.G1(wo), 1 / (1 + lo)), 16 * FLT_EPSILON) << alpha;
            ASSERT_LE(relativeError(d.G(wo, wi), 1 / (1 + lo + li)), 16 * FLT_EPSILON) << alpha;
        }
    }
    // Anisotropic: alpha along the azimuth of w, sqrt(cos^2 phi ax^2 + sin^2 phi ay^2).
    glint::TrowbridgeReitz a(0.1f, 0.6f);
    Vec3f w = woAt(70);
    double cosPhi = std::cos(0.7), sinPhi = std::sin(0.7);
    double alpha2 = cosPhi * cosPhi * 0.01 + sinPhi * sinPhi * 0.36;
    double tan2 = std::pow(std::tan(70 * kPi / 180), 2);
    EXPECT_NEAR(a.Lambda(w), (std::sqrt(1 + alpha2 * tan2) - 1) / 2, 1e-5);
}

TEST(TrowbridgeReitz, GrazingAndSmoothAreZeroNotNaN) {
    glint::TrowbridgeReitz d(0.3f);
    Vec3f grazing{0.6f, 0.8f, 0}, up{0, 0, 1};
    EXPECT_EQ(d.G1(grazing), 0);
    EXPECT_EQ(d.G(grazing, up), 0);
    EXPECT_EQ(d.D(grazing, up), 0);
    EXPECT_TRUE(std::isfinite(d.Lambda(grazing)));
    EXPECT_EQ(d.D(grazing), 0);
    EXPECT_EQ(d.D(Vec3f{0, 0, -1}), 0);
    // A smooth distribution has no density anywhere, and its one normal is the surface's.
    glint::TrowbridgeReitz mirror(0);
    EXPECT_TRUE(mirror.effectivelySmooth());
    EXPECT_FALSE(glint::TrowbridgeReitz(glint::TrowbridgeReitz::kSmoothAlpha).effectivelySmooth());
    EXPECT_EQ(mirror.D(up), 0);
    EXPECT_EQ(mirror.D(up, up), 0);
    EXPECT_EQ(mirror.G1(woAt(60)), 1);
    EXPECT_EQ(mirror.sampleVisibleNormal(woAt(60), {0.3f, 0.3f}), up);
    EXPECT_EQ(glint::roughnessToAlpha(0.5f), 0.25f);
}

// pbrt-v3's FrConductor: the conductor's Fresnel reflectance in real arithmetic, a different
// formulation from fresnelComplex's complex one.
double frConductorReal(double cosI, double n, double k) {
    double cos2 = cosI * cosI, sin2 = 1 - cos2;
    double t0 = n * n - k * k - sin2;
    double a2b2 = std::sqrt(t0 * t0 + 4 * n * n * k * k);
    double t1 = a2b2 + cos2;
    double a = std::sqrt(0.5 * (a2b2 + t0));
    double t2 = 2 * cosI * a;
    double rs = (t1 - t2) / (t1 + t2);
    double t3 = cos2 * a2b2 + sin2 * sin2;
    double t4 = t2 * sin2;
    double rp = rs * (t3 - t4) / (t3 + t4);
    return (rp + rs) / 2;
}

TEST(Fresnel, ConductorMatchesTheRealFormulation) {
    for (auto [n, k] : {std::pair{0.143119f, 3.98316f},
                        {1.44248f, 1.60322f},
                        {0.2f, 0.5f},
                        {2.5f, 0.1f},
                        {0.05f, 4.f}})
        for (int deg = 0; deg <= 90; deg += 3) {
            float c = float(std::cos(deg * kPi / 180));
            EXPECT_NEAR(glint::fresnelComplex(c, {n, k}), frConductorReal(c, n, k), 2e-6)
                << n << " + " << k << "i at " << deg;
        }
    // Normal incidence: ((n - 1)^2 + k^2) / ((n + 1)^2 + k^2).
    EXPECT_NEAR(glint::fresnelComplex(1, {0.2f, 3.f}), (0.64 + 9) / (1.44 + 9), 1e-6);
    // Grazing incidence reflects everything; no boundary, nothing.
    EXPECT_EQ(glint::fresnelComplex(0, {0.2f, 3.f}), 1);
    EXPECT_EQ(glint::fresnelComplex(0.3f, {1, 0}), 0);
    EXPECT_EQ(glint::fresnelComplex(0, {1, 0}), 0);
}

TEST(Fresnel, ConductorWithoutAbsorptionIsTheDielectric) {
    for (float eta : {1.5f, 2.4f, 1 / 1.5f})
        for (int deg = 0; deg < 90; ++deg) {
            float c = float(std::cos(deg * kPi / 180));
            EXPECT_NEAR(glint::fresnelComplex(c, {eta, 0}), glint::fresnelDielectric(c, eta), 1e-6)
                << eta << " at " << deg;
        }
}

TEST(Fresnel, SchlickInterpolatesFromF0ToOne) {
    EXPECT_FLOAT_EQ(glint::dielectricF0(1.5f), 0.04f);
    EXPECT_FLOAT_EQ(glint::fresnelSchlick(1, 0.04f), 0.04f);
    EXPECT_FLOAT_EQ(glint::fresnelSchlick(0, 0.04f), 1);
    EXPECT_FLOAT_EQ(glint::fresnelSchlick(-0.5f, 0.04f), glint::fresnelSchlick(0.5f, 0.04f));
    EXPECT_NEAR(glint::fresnelSchlick(0.5f, 0.04f), 0.04 + 0.96 / 32, 1e-7);
    Colour f = glint::fresnelSchlick(0.2f, kTint);
    EXPECT_NEAR(f.b, 0.3 + 0.7 * std::pow(0.8, 5), 1e-6);
}

// ---- Frame --------------------------------------------------------------------------------------

TEST(Frame, FromNormalIsOrthonormalAndRightHanded) {
    std::vector<Vec3f> normals = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0},   {-1, 0, 0},
                                  {0, 1, 0}, {0, -1, 0}, {0, 0, -0.f}};
    normals.back() = glint::normalize(Vec3f{1e-4f, 0, -1});
    glint::Rng rng(10, 10);
    for (int i = 0; i < 10000; ++i) normals.push_back(randomDirection(rng));
    for (const Vec3f& n : normals) {
        glint::Frame f = glint::Frame::fromNormal(n);
        EXPECT_EQ(f.n, n);
        EXPECT_NEAR(glint::length(f.s), 1, 4 * FLT_EPSILON);
        EXPECT_NEAR(glint::length(f.t), 1, 4 * FLT_EPSILON);
        EXPECT_NEAR(glint::dot(f.s, f.t), 0, 4 * FLT_EPSILON);
        EXPECT_NEAR(glint::dot(f.s, f.n), 0, 4 * FLT_EPSILON);
        EXPECT_NEAR(glint::dot(f.t, f.n), 0, 4 * FLT_EPSILON);
        Vec3f c = glint::cross(f.s, f.t);
        EXPECT_NEAR(glint::dot(c, f.n), 1, 4 * FLT_EPSILON) << n.x << " " << n.y << " " << n.z;
        // Round trip, and the normal is the local z axis.
        Vec3f v = randomDirection(rng);
        Vec3f back = f.fromLocal(f.toLocal(v));
        EXPECT_NEAR(back.x, v.x, 4 * FLT_EPSILON);
        EXPECT_NEAR(back.y, v.y, 4 * FLT_EPSILON);
        EXPECT_NEAR(back.z, v.z, 4 * FLT_EPSILON);
        EXPECT_NEAR(f.toLocal(n).z, 1, 4 * FLT_EPSILON);
        if (HasFailure()) return;
    }
}

}  // namespace
