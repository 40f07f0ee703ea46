// SPDX-License-Identifier: Apache-2.0
// How the path tracer chooses the light it samples at a vertex, and the probability of that
// choice for multiple importance sampling: in proportion to power, or by a light BVH
// (light_bvh.h) over the lights' parts, with the lights it cannot bound chosen apart.
#pragma once

#include <glint/glint.h>
#include <glint/light_parts.h>

#include "light_bvh.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

namespace glint::integrators {

class LightSelection {
  public:
    /// Auto: the BVH where the lights have at least kAutoBvhParts bounded parts (emissive
    /// triangles, point and spot lights, shape lights), power below.
    enum class Mode { Power, Bvh, Auto };
    /// A scene of a few hundred small emitters is where choosing by power goes astray: under a
    /// ceiling of 512 emissive triangles the BVH has 0.056 of power's relMSE at 16 spp
    /// (LightSampler.TheBvh...), while a handful of lights gains little from it, and a box lit by
    /// one lamp (the Cornell box's 2 triangles) keeps its images.
    static constexpr size_t kAutoBvhParts = 256;

    /// A light chosen for a point and, for a light with parts, the part.
    struct Choice {
        const Light* light = nullptr;
        const LightParts* parts = nullptr;  // set when one part was chosen
        uint32_t part = 0;
        float pmf = 0;
    };

    void prepare(std::span<const Light* const> lights, const Bounds3f& sceneBounds, Mode mode) {
        mode_ = mode;
        lights_.assign(lights.begin(), lights.end());
        indexOf_.clear();
        for (size_t i = 0; i < lights.size(); ++i) indexOf_[lights[i]] = uint32_t(i);
        // By power; uniform where no light reports any.
        selectPdf_.assign(lights.size(), 0.f);
        cdf_.assign(lights.size(), 0.f);
        double total = 0;
        std::vector<double> power(lights.size());
        for (size_t i = 0; i < lights.size(); ++i) {
            float p = lights[i]->power(sceneBounds);
            power[i] = std::isfinite(p) && p > 0 ? p : 0;
            total += power[i];
        }
        double acc = 0;
        for (size_t i = 0; i < lights.size(); ++i) {
            double p = total > 0 ? power[i] / total : 1.0 / double(lights.size());
            selectPdf_[i] = float(p);
            acc += p;
            cdf_[i] = float(acc);
        }
        if (!cdf_.empty()) cdf_.back() = 1;
        if (mode_ == Mode::Auto) mode_ = boundedParts() >= kAutoBvhParts ? Mode::Bvh : Mode::Power;
        if (mode_ == Mode::Bvh) prepareBvh();
    }

    /// One light (and part) for the point p of normal n (zero: none), from u in [0, 1).
    std::optional<Choice> sample(const Vec3f& p, const Vec3f& n, float u) const {
        if (lights_.empty()) return std::nullopt;
        if (mode_ == Mode::Power) {
            size_t i = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u) - cdf_.begin());
            i = std::min(i, lights_.size() - 1);
            while (i > 0 && selectPdf_[i] == 0) --i;  // u on a zero-width step
            if (!(selectPdf_[i] > 0)) return std::nullopt;
            return Choice{lights_[i], nullptr, 0, selectPdf_[i]};
        }
        if (u < pApart_) {
            size_t k = std::min(size_t(u / pApart_ * float(apart_.size())), apart_.size() - 1);
            return Choice{lights_[apart_[k]], nullptr, 0, pApart_ / float(apart_.size())};
        }
        float ub = pApart_ > 0 ? std::min((u - pApart_) / (1 - pApart_), kOneMinusEpsilon) : u;
        std::optional<LightBvh::Choice> c = bvh_->sample(p, n, ub);
        if (!c) return std::nullopt;
        const Entry& e = entries_[c->entry];
        return Choice{lights_[e.light], e.parts, e.part, c->pmf * (1 - pApart_)};
    }

    /// Samples the choice: Light::sample(), or LightParts::samplePart() for a part.
    static bool sampleChoice(const Choice& c, const Vec3f& p, Vec2f u, LightSample* s) {
        return c.parts ? c.parts->samplePart(c.part, p, u, s) : c.light->sample(p, u, s);
    }

    /// The density per unit solid angle with which choosing a light at (p, n) and sampling it
    /// reaches `hit`, a point on the area light hit.light; zero for lights not chosen here.
    float pdfOfHit(const Vec3f& p, const Vec3f& n, const SurfaceHit& hit) const {
        auto it = indexOf_.find(hit.light);
        if (it == indexOf_.end()) return 0;
        uint32_t i = it->second;
        if (mode_ == Mode::Power) return selectPdf_[i] * hit.light->pdfOfHit(p, hit);
        if (firstEntry_[i] == kApart) return apartPmf() * hit.light->pdfOfHit(p, hit);
        const LightParts* parts = entries_[firstEntry_[i]].parts;
        uint32_t part = parts->partOf(hit);
        if (part >= parts->partCount()) return 0;
        return bvh_->pmf(p, n, firstEntry_[i] + part) * (1 - pApart_) *
               parts->pdfOfHitInPart(p, hit);
    }

    /// The probability of choosing lights()[i], a light at infinity, at (p, n).
    float pmfOfInfinite(size_t i) const {
        return mode_ == Mode::Power ? selectPdf_[i] : (firstEntry_[i] == kApart ? apartPmf() : 0);
    }

    /// Whether `light` is one this selection chooses (for MIS of emission found by a path).
    bool chooses(const Light* light) const { return indexOf_.count(light) > 0; }

  private:
    struct Entry {
        uint32_t light;
        const LightParts* parts;
        uint32_t part;
    };
    static constexpr uint32_t kApart = 0xffffffffu;
    static constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

    float apartPmf() const { return apart_.empty() ? 0 : pApart_ / float(apart_.size()); }

    // The parts the BVH would hold: those of every finite light that bounds itself.
    size_t boundedParts() const {
        size_t n = 0;
        for (const Light* l : lights_) {
            const auto* parts = dynamic_cast<const LightParts*>(l);
            if (parts && !l->isInfinite()) n += parts->partCount();
        }
        return n;
    }

    // The BVH over every part of every light that bounds itself; the others (lights at
    // infinity, directions, lights that do not know LightParts) are chosen apart, uniformly,
    // each as likely as the whole BVH (pbrt-v4's BVHLightSampler).
    void prepareBvh() {
        entries_.clear();
        apart_.clear();
        firstEntry_.assign(lights_.size(), kApart);
        std::vector<LightBounds> bounds;
        for (size_t i = 0; i < lights_.size(); ++i) {
            const auto* parts = dynamic_cast<const LightParts*>(lights_[i]);
            if (!parts || lights_[i]->isInfinite() || parts->partCount() == 0) {
                apart_.push_back(uint32_t(i));
                continue;
            }
            firstEntry_[i] = uint32_t(entries_.size());
            for (uint32_t k = 0; k < parts->partCount(); ++k) {
                entries_.push_back({uint32_t(i), parts, k});
                bounds.push_back(parts->partBounds(k));
            }
        }
        // As by power: where no part reports any, every part counts alike.
        bool anyPower = std::any_of(bounds.begin(), bounds.end(),
                                    [](const LightBounds& b) { return b.phi > 0; });
        if (!anyPower)
            for (LightBounds& b : bounds) b.phi = 1;
        bvh_ = std::make_unique<LightBvh>(bounds);
        size_t units = apart_.size() + (bvh_->empty() ? 0 : 1);
        pApart_ = units > 0 ? float(apart_.size()) / float(units) : 0;
    }

    Mode mode_ = Mode::Power;
    std::vector<const Light*> lights_;
    std::unordered_map<const Light*, uint32_t> indexOf_;
    std::vector<float> selectPdf_, cdf_;
    // The BVH mode's.
    std::vector<Entry> entries_;
    std::vector<uint32_t> apart_, firstEntry_;
    std::unique_ptr<LightBvh> bvh_;
    float pApart_ = 0;
};

}  // namespace glint::integrators
