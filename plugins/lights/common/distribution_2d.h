// SPDX-License-Identifier: Apache-2.0
// Piecewise-constant distributions over [0, 1) and [0, 1)^2, sampled by inverting their CDFs
// (pbrt's Distribution1D/Distribution2D): a sample lands in a cell with probability in
// proportion to the cell's value and uniformly inside it. Header-only, so that it is tested
// without an image or a plugin (tests/unit/distribution_test.cpp).
#pragma once

#include <glint/math.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace glint::lights {

/// A piecewise-constant density over [0, 1) with `n` equal cells. Negative and non-finite
/// values count as zero; a function that is zero everywhere samples uniformly (its pdf is then
/// 1 everywhere), so that nothing divides by zero.
class Distribution1D {
  public:
    Distribution1D() = default;
    explicit Distribution1D(std::span<const float> f) : func_(f.begin(), f.end()) {
        size_t n = func_.size();
        for (float& v : func_) v = std::isfinite(v) && v > 0 ? v : 0.f;
        cdf_.assign(n + 1, 0.0);
        for (size_t i = 0; i < n; ++i) cdf_[i + 1] = cdf_[i] + double(func_[i]) / double(n);
        integral_ = n > 0 ? cdf_[n] : 0.0;
        if (n > 0 && !(integral_ > 0)) {
            // Zero everywhere: sample uniformly instead.
            std::fill(func_.begin(), func_.end(), 1.f);
            for (size_t i = 0; i <= n; ++i) cdf_[i] = double(i) / double(n);
            uniform_ = true;
        } else {
            for (size_t i = 1; i <= n; ++i) cdf_[i] /= integral_;
        }
    }

    int count() const { return int(func_.size()); }
    /// The integral of the function over [0, 1) (the mean of its cells); 0 when it is zero
    /// everywhere, although it then samples uniformly.
    double integral() const { return uniform_ ? 0.0 : integral_; }
    /// The cell's value as sampled (1 for every cell when the function is zero everywhere).
    float value(int i) const { return func_[size_t(i)]; }

    /// The cell that x in [0, 1) falls in (x outside is clamped to the first or last).
    int cellOf(float x) const {
        int n = count();
        int i = int(x * float(n));
        return std::clamp(i, 0, n - 1);
    }
    /// Density over [0, 1) of cell i.
    float pdfOfCell(int i) const {
        return uniform_ ? 1.f : float(double(func_[size_t(i)]) / integral_);
    }
    float pdf(float x) const { return pdfOfCell(cellOf(x)); }

    /// Maps u in [0, 1) to x in [0, 1): the cell by the CDF, the position inside it by the
    /// offset of u between the cell's CDF steps. Cells of value zero are never returned. The
    /// result always lies in the cell it reports (cellOf(x) == *cell), whatever the rounding.
    float sample(float u, float* pdf = nullptr, int* cell = nullptr) const {
        int n = count();
        // The last i with cdf[i] <= u, among the cells of non-zero width.
        auto it = std::upper_bound(cdf_.begin(), cdf_.end(), double(u));
        int i = std::clamp(int(it - cdf_.begin()) - 1, 0, n - 1);
        while (i > 0 && func_[size_t(i)] == 0) --i;  // u at the top of a run of empty cells
        while (i < n - 1 && func_[size_t(i)] == 0) ++i;
        double width = cdf_[size_t(i) + 1] - cdf_[size_t(i)];
        double du = width > 0 ? (double(u) - cdf_[size_t(i)]) / width : 0.5;
        du = std::clamp(du, 0.0, 1.0);
        float x = float((double(i) + du) / double(n));
        // Rounding may put x on the next cell's edge (or at 1): step back inside cell i.
        float lo = float(double(i) / double(n));
        while (x > lo && cellOf(x) > i) x = std::nextafter(x, 0.f);
        while (cellOf(x) < i) x = std::nextafter(x, 1.f);
        if (pdf) *pdf = pdfOfCell(i);
        if (cell) *cell = i;
        return x;
    }

  private:
    std::vector<float> func_;
    std::vector<double> cdf_;
    double integral_ = 0;
    bool uniform_ = false;
};

/// A piecewise-constant density over [0, 1)^2 from nu x nv cells, f[v * nu + u] (row v, column
/// u): the marginal picks a row in proportion to the row's sum, the row's conditional picks a
/// column. pdf(p) is the joint density over [0, 1)^2: f(cell) / mean(f).
class Distribution2D {
  public:
    Distribution2D() = default;
    Distribution2D(std::span<const float> f, int nu, int nv) : nu_(nu), nv_(nv) {
        conditional_.reserve(size_t(nv));
        std::vector<float> rows(static_cast<size_t>(nv));
        for (int v = 0; v < nv; ++v) {
            conditional_.emplace_back(f.subspan(size_t(v) * size_t(nu), size_t(nu)));
            rows[size_t(v)] = float(conditional_.back().integral());
        }
        marginal_ = Distribution1D(rows);
    }

    int width() const { return nu_; }
    int height() const { return nv_; }
    /// The mean of the function over its cells (0 when it is zero everywhere).
    double integral() const { return marginal_.integral(); }

    /// Maps u in [0, 1)^2 to a point in [0, 1)^2 and its density; `cell` gets (column, row).
    Vec2f sample(Vec2f u, float* pdf = nullptr, int* column = nullptr, int* row = nullptr) const {
        float pdfV = 0, pdfU = 0;
        int v = 0, c = 0;
        float y = marginal_.sample(u.y, &pdfV, &v);
        float x = conditional_[size_t(v)].sample(u.x, &pdfU, &c);
        if (pdf) *pdf = pdfU * pdfV;
        if (column) *column = c;
        if (row) *row = v;
        return {x, y};
    }
    /// The density of cell (column, row).
    float pdfOfCell(int column, int row) const {
        return marginal_.pdfOfCell(row) * conditional_[size_t(row)].pdfOfCell(column);
    }
    float pdf(Vec2f p) const {
        int row = marginal_.cellOf(p.y);
        return pdfOfCell(conditional_[size_t(row)].cellOf(p.x), row);
    }

  private:
    int nu_ = 0, nv_ = 0;
    std::vector<Distribution1D> conditional_;
    Distribution1D marginal_;
};

}  // namespace glint::lights
