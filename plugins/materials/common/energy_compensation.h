// SPDX-License-Identifier: Apache-2.0
// Kulla and Conty's energy compensation for GGX reflection ("Revisiting Physically Based Shading
// at Imageworks", SIGGRAPH 2017 course). A single-scattering microfacet lobe drops the light that
// reflects more than once among the microfacets: a white lobe (F = 1) reflects only E(mu_o) of
// what reaches it from direction mu_o = cos theta_o, as little as 0.5 at roughness 1. The
// compensation adds a second, diffuse-like lobe that returns exactly what is missing,
//
//   f_ms(wo, wi) = (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - Eavg)),   Eavg = 2 int E(mu) mu dmu,
//
// whose albedo at wo is 1 - E(mu_o): white, the two lobes reflect everything. With a Fresnel
// reflectance below one, every bounce among the microfacets keeps about Favg (F averaged over the
// hemisphere) of the light, and the bounces past the first add up to Favg^2 Eavg (1 - Eavg) /
// (1 - Favg (1 - Eavg)) of the incident light; f_ms, whose hemispherical albedo is 1 - Eavg, is
// multiplied by
//
//   tint = Favg^2 Eavg / (1 - Favg (1 - Eavg)),
//
// which is 1 for F = 1 and vanishes with Favg. The lobe is reciprocal (symmetric in mu_o and
// mu_i) and is sampled by the cosine.
//
// E(mu, alpha) is tabulated by quadrature of the single-scattering lobe itself over roughness
// sqrt(alpha) and mu, and interpolated bilinearly. Each row of the table (one roughness) is
// computed once per process (per plugin module: each has its own copy of this header's statics),
// when a lobe first needs it, under std::call_once, so that threads share it safely and a scene
// pays only for the roughnesses it has (a row takes about 5 ms); Eavg is the exact hemispherical
// average of that interpolant, so the two lobes' albedos add up to 1 + (the interpolant's error in
// E), with no second error from Eavg. An anisotropic distribution is looked up at the geometric
// mean of its two alphas (as Cycles does): an approximation, exact when they are equal.
#pragma once

#include <glint/math.h>
#include <glint/microfacet.h>
#include <glint/shading.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>

namespace glint::materials {

/// The directional albedo E(mu) of the white (F = 1) single-scattering GGX lobe of `d`, by
/// quadrature over the lobe's own visible-normal sampling: a normal drawn from the visible normals
/// reflects wo with weight f |cos theta_i| / pdf = G2(wo, wi) / G1(wo), so E is the integral of
/// that weight over the unit square of sampleVisibleNormal's u. The weight is bounded by 1 and
/// goes to 0 continuously as wi reaches the horizon, which normals past about 45 degrees send it
/// below; those lie where 1 - u.y is below about alpha^2 (at normal incidence exactly below
/// alpha^2 / (1 + alpha^2)), a sliver at low roughness. The substitution 1 - u.y = v^4 spreads
/// that sliver over v < sqrt(alpha) and a midpoint rule in (u.x, v) then resolves it at every
/// alpha; its weights are normalised to add up to 1, so that a weight of 1 everywhere (grazing wo)
/// gives exactly 1. wo is in the xz-plane, about which the integrand is symmetric in u.x: half
/// the square is summed.
inline double whiteGgxAlbedo(const TrowbridgeReitz& d, float mu, int n) {
    if (d.effectivelySmooth()) return 1;
    mu = std::clamp(mu, 0.f, 1.f);
    Vec3f wo{std::sqrt(1 - mu * mu), 0, mu};
    // G2 / G1 = (1 + Lambda_o) / (1 + Lambda_o + Lambda_i), finite at grazing wo, where
    // Lambda_o is the largest float and the weight 1 wherever wi is above the surface.
    double onePlusLambdaO = 1 + double(d.Lambda(wo));
    const int columns = n / 2;  // u.x in [0, 1/2)
    double sum = 0, weights = 0;
    for (int j = 0; j < n; ++j) {
        double v = (j + 0.5) / n, v3 = v * v * v;
        float uy = float(1 - v3 * v);
        double jacobian = 4 * v3;  // d(1 - u.y) / dv
        weights += jacobian;
        for (int i = 0; i < columns; ++i) {
            Vec2f u{(float(i) + 0.5f) / float(n), uy};
            Vec3f wi = reflect(wo, d.sampleVisibleNormal(wo, u));
            if (wi.z <= 0) continue;
            sum += jacobian / (1 + double(d.Lambda(wi)) / onePlusLambdaO);
        }
    }
    return sum / (weights * columns);
}

/// E(mu, alpha) and Eavg(alpha) of the white GGX lobe, tabulated (see the header comment). The
/// nodes are uniform in roughness r = sqrt(alpha) and in x = sqrt(mu): E dips near grazing
/// incidence over a range of mu about alpha wide (from 1 at mu = 0, where every visible normal
/// reflects wo upwards), which uniform nodes in mu would step over at low roughness.
class GgxAlbedoTable {
  public:
    static constexpr int kRoughnessNodes = 32, kMuNodes = 32;
    /// Quadrature points per side of whiteGgxAlbedo's square. The table's tests
    /// (tests/unit/bsdf_test.cpp) hold it to quadratures of eval() and the compensated lobe's
    /// albedo to 1.
    static constexpr int kQuadrature = 64;

    static const GgxAlbedoTable& get() {
        static const GgxAlbedoTable table;
        return table;
    }
    GgxAlbedoTable(const GgxAlbedoTable&) = delete;
    GgxAlbedoTable& operator=(const GgxAlbedoTable&) = delete;

    /// Where a roughness falls between two rows of the table: row and weight of the next.
    struct Row {
        int index = 0;
        float t = 0;
    };
    /// Computes the two rows around `roughness` if no call has yet.
    Row rowOf(float roughness) const {
        float x = std::clamp(roughness, 0.f, 1.f) * float(kRoughnessNodes - 1);
        int i = std::min(int(x), kRoughnessNodes - 2);
        for (int k : {i, i + 1}) std::call_once(computed_[k], [this, k] { computeRow(k); });
        return {i, x - float(i)};
    }

    /// E(mu) interpolated bilinearly (in r and sqrt(mu)) at `row`.
    float E(const Row& row, float mu) const {
        float x = std::sqrt(std::clamp(mu, 0.f, 1.f)) * float(kMuNodes - 1);
        int j = std::min(int(x), kMuNodes - 2);
        float t = x - float(j);
        const auto& a = e_[row.index];
        const auto& b = e_[row.index + 1];
        float ea = a[j] + (a[j + 1] - a[j]) * t, eb = b[j] + (b[j + 1] - b[j]) * t;
        return ea + (eb - ea) * row.t;
    }
    /// Eavg = 2 int E mu dmu of the interpolant at `row` (exact: it is linear in each row).
    float Eavg(const Row& row) const {
        float a = eAvg_[row.index], b = eAvg_[row.index + 1];
        return a + (b - a) * row.t;
    }

  private:
    GgxAlbedoTable() = default;

    // Writes row i, which no reader touches before call_once has returned.
    void computeRow(int i) const {
        const double h = 1.0 / (kMuNodes - 1);
        TrowbridgeReitz d(roughnessToAlpha(float(i) / float(kRoughnessNodes - 1)));
        auto& row = e_[i];
        for (int j = 0; j < kMuNodes; ++j) {
            double x = j * h;
            // E <= 1 exactly; the quadrature's sum may round a hair above it.
            row[j] = float(std::min(whiteGgxAlbedo(d, float(x * x), kQuadrature), 1.0));
        }
        // Eavg = 2 int E mu dmu = 4 int E(x) x^3 dx, E linear in x on each [a, b]:
        // int (E_a (b - x) + E_b (x - a)) / h x^3 dx, in closed form.
        double avg = 0;
        for (int j = 0; j + 1 < kMuNodes; ++j) {
            double a = j * h, b = a + h;
            double i3 = (std::pow(b, 4) - std::pow(a, 4)) / 4;
            double i4 = (std::pow(b, 5) - std::pow(a, 5)) / 5;
            avg += (row[j] * (b * i3 - i4) + row[j + 1] * (i4 - a * i3)) / h;
        }
        eAvg_[i] = float(std::min(4 * avg, 1.0));
    }

    mutable std::array<std::once_flag, kRoughnessNodes> computed_;
    mutable std::array<std::array<float, kMuNodes>, kRoughnessNodes> e_{};
    mutable std::array<float, kRoughnessNodes> eAvg_{};
};

/// 2 int F(mu) mu dmu, the hemispherical average of a reflectance F(mu) that varies smoothly
/// (a conductor's: it has no critical angle), by composite Simpson on 64 panels. Its error,
/// h^4 / 180 max |d^4/dmu^4 (F mu)| with h = 1/64, is below 10^-6 for the measured metals;
/// tests/unit/bsdf_test.cpp checks gold's against a rule of 4096 panels.
template <typename Fresnel>
Colour hemisphericalAverage(const Fresnel& fresnel) {
    constexpr int kPanels = 64;
    Colour sum;
    for (int i = 0; i <= 2 * kPanels; ++i) {
        float mu = float(i) / float(2 * kPanels);
        float w = (i == 0 || i == 2 * kPanels) ? 1.f : (i % 2 == 1 ? 4.f : 2.f);
        sum += fresnel(mu) * (w * mu);
    }
    return sum * (2.f / (6.f * float(kPanels)));
}

/// Favg of Schlick's Fresnel from f0 to f90: 2 int (f0 + (f90 - f0) (1 - mu)^5) mu dmu
/// = f0 + (f90 - f0) / 21, in closed form (2 int (1 - mu)^5 mu dmu = 2 B(2, 6) = 1 / 21).
inline Colour schlickAverage(const Colour& f0, const Colour& f90) {
    auto avg = [](float a, float b) { return a + (b - a) / 21; };
    return {avg(f0.r, f90.r), avg(f0.g, f90.g), avg(f0.b, f90.b)};
}

/// Kulla and Conty's compensation lobe for one distribution and average Fresnel reflectance,
/// times `weight` (a mixture's share of it). Inactive, adding nothing, for a smooth
/// distribution and wherever the table loses nothing; directions are given by their cosines
/// to the normal, both above the surface.
class EnergyCompensation {
  public:
    EnergyCompensation() = default;
    EnergyCompensation(const TrowbridgeReitz& d, const Colour& fresnelAverage, float weight = 1) {
        if (d.effectivelySmooth() || !(weight > 0)) return;
        table_ = &GgxAlbedoTable::get();
        row_ = table_->rowOf(std::sqrt(std::sqrt(d.alphaX() * d.alphaY())));
        float eAvg = table_->Eavg(row_);
        if (!(eAvg < 1)) {
            table_ = nullptr;
            return;
        }
        scale_ = 1 / (kPi * (1 - eAvg));
        auto tint = [&](float f) { return f * f * eAvg / (1 - f * (1 - eAvg)) * weight; };
        tint_ = {tint(fresnelAverage.r), tint(fresnelAverage.g), tint(fresnelAverage.b)};
    }

    bool active() const { return table_ != nullptr; }
    /// 1 - E(mu): what the white single-scattering lobe loses at mu, and the white
    /// compensation lobe's albedo there.
    float lost(float mu) const { return active() ? 1 - table_->E(row_, mu) : 0; }
    /// Kulla and Conty's Fresnel factor (times the weight).
    const Colour& tint() const { return tint_; }
    /// The compensation lobe's albedo at mu, tint (1 - E(mu)).
    Colour albedo(float mu) const { return tint_ * lost(mu); }

    Colour eval(float cosO, float cosI) const {
        if (!active()) return {};
        return tint_ * (lost(cosO) * lost(cosI) * scale_);
    }

  private:
    const GgxAlbedoTable* table_ = nullptr;
    GgxAlbedoTable::Row row_;
    float scale_ = 0;
    Colour tint_;
};

}  // namespace glint::materials
