// SPDX-License-Identifier: Apache-2.0
// An implicit function along one ray, g(t) = f(o + t d) - level, with the evaluation counts the
// root finders are compared by, and POV-Ray's max_gradient monitor.
#pragma once

#include "tape.h"

#include <glint/math.h>

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace glint::implicit {

/// Evaluations of the tape, by kind: values, value and slope (or gradient) by forward-mode
/// differentiation, and interval enclosures.
struct EvalCounts {
    uint64_t f = 0, gradient = 0, interval = 0;
    void add(const EvalCounts& o) {
        f += o.f;
        gradient += o.gradient;
        interval += o.interval;
    }
    uint64_t total() const { return f + gradient + interval; }
};

/// POV-Ray's check of `max_gradient`: the largest gradient seen between evaluations of a ray
/// (|g(b) - g(a)| / |p(b) - p(a)|), and a warning when it exceeds the bound the method relied
/// on. Shared by all rays of a shape (threads update it with an atomic maximum).
class GradientMonitor {
  public:
    explicit GradientMonitor(double bound) : bound_(bound) {}
    void observe(double slope) {
        if (!(slope > 0) || std::isinf(slope)) return;
        double cur = seen_.load(std::memory_order_relaxed);
        while (slope > cur && !seen_.compare_exchange_weak(cur, slope, std::memory_order_relaxed)) {
        }
    }
    double seen() const { return seen_.load(std::memory_order_relaxed); }
    double bound() const { return bound_; }
    bool exceeded() const { return seen() > bound_; }
    /// POV-Ray's message, or empty when the bound held.
    std::string warning() const {
        if (!exceeded()) return {};
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the maximum gradient found was %.6g, but max_gradient is %.6g: surfaces "
                      "may be missing; raise max_gradient to at least %.6g",
                      seen(), bound_, seen());
        return buf;
    }

  private:
    double bound_;
    std::atomic<double> seen_{0};
};

/// g(t) = f(o + t d) - level for a ray in object space, in double.
class RayFunction {
  public:
    RayFunction(const Tape& tape, double level, const Vec3d& o, const Vec3d& d, EvalCounts* counts)
        : tape_(tape), level_(level), o_(o), d_(d), speed_(length(d)), counts_(counts) {}

    const Tape& tape() const { return tape_; }
    double level() const { return level_; }
    const Vec3d& direction() const { return d_; }
    EvalCounts& counts() const { return *counts_; }
    /// |d|: object-space distance per unit of t.
    double speed() const { return speed_; }
    Vec3d at(double t) const { return o_ + d_ * t; }

    /// g(t). Never NaN or infinite: an undefined value counts as far outside (the largest
    /// double), an infinite one as the largest of its sign.
    double value(double t) const {
        ++counts_->f;
        Vec3d p = at(t);
        return finite(evaluateTape<double>(tape_, p.x, p.y, p.z) - level_);
    }
    /// g(t) and g'(t).
    std::pair<double, double> valueSlope(double t) const {
        ++counts_->gradient;
        using J = Jet<double, 1>;
        J x = seed(o_.x, d_.x, t), y = seed(o_.y, d_.y, t), z = seed(o_.z, d_.z, t);
        J r = evaluateTape<J>(tape_, x, y, z);
        return {finite(r.v - level_), r.d[0]};
    }
    /// Enclosures of g and of g' over t in [t0, t1] (the segment's points in interval
    /// arithmetic, so rounding in o + t d is covered).
    Jet<Interval, 1> range(double t0, double t1) const {
        ++counts_->interval;
        using J = Jet<Interval, 1>;
        Interval t(t0, t1);
        auto axis = [&](double o, double d) {
            J j;
            j.v = Interval(o) + t * Interval(d);
            j.d[0] = Interval(d);
            return j;
        };
        J r = evaluateTape<J>(tape_, axis(o_.x, d_.x), axis(o_.y, d_.y), axis(o_.z, d_.z));
        r.v = r.v - Interval(level_);
        return r;
    }

  private:
    static double finite(double v) {
        if (std::isnan(v)) return DBL_MAX;
        return std::clamp(v, -DBL_MAX, DBL_MAX);
    }
    static Jet<double, 1> seed(double o, double d, double t) {
        Jet<double, 1> j;
        j.v = o + t * d;
        j.d[0] = d;
        return j;
    }

    const Tape& tape_;
    double level_;
    Vec3d o_, d_;
    double speed_;
    EvalCounts* counts_;
};

}  // namespace glint::implicit
