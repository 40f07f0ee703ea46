// SPDX-License-Identifier: Apache-2.0
// glint_bench_implicit: speed against accuracy of the implicit surface's root finders
// (plugins/shapes/implicit/root_finders.h), the data of tools/chart-implicit. Per surface of
// tests/stability/implicit_cases.h (the failure map's functions, containers and settings, and a
// torus, a heart and a smooth union) and per method, the first crossing of a fixed set of
// camera-like rays (a pinhole camera's view of the surface's container, the rays that enter it),
// one thread: the time per ray (the thread's CPU time, the median of rounds in which the
// methods take turns on chunks of the rays), the f, gradient and interval evaluations per ray, and
// against interval subdivision (the reference, run once apart from the timed rounds): rays missed,
// rays with a wrong root (a crossing farther from the reference's than both brackets' widths), rays
// hit that the reference misses, and the hit position's mean and largest distance from the
// reference's (over the container's size, where both hit and the root is right).
//
// With --maps it also writes the failure maps: for each failure-map case and method, the
// outcome of every ray of the case's pixel grid (implicit_cases.h's gridRays) against the
// interval reference, one letter per ray (h right hit, e right miss, m missed, w wrong root,
// f false hit), row-major from the top left.
//
//   glint_bench_implicit [--smoke] [--repeats N] [--resolution WxH] [--map-size WxH]
//                        [--csv FILE] [--maps FILE]
#include "implicit_cases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace cases = glint::implicit_cases;
namespace im = glint::implicit;

namespace {

struct Options {
    int repeats = 5, width = 96, height = 72, mapWidth = 96, mapHeight = 96;
    std::string csv, maps;
};

void usage(int status) {
    std::fprintf(stderr,
                 "usage: glint_bench_implicit [--smoke] [--repeats N] [--resolution WxH] "
                 "[--map-size WxH] [--csv FILE] [--maps FILE]\n");
    std::exit(status);
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "glint_bench_implicit: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        auto size = [&](int* w, int* h) {
            std::string r = next();
            if (std::sscanf(r.c_str(), "%dx%d", w, h) != 2 || *w < 1 || *h < 1) {
                std::fprintf(stderr, "glint_bench_implicit: %s takes WxH, not \"%s\"\n", a.c_str(),
                             r.c_str());
                std::exit(2);
            }
        };
        if (a == "--smoke") {
            o.repeats = 1;
            o.width = 12;
            o.height = 9;
            o.mapWidth = o.mapHeight = 16;
        } else if (a == "--repeats") {
            o.repeats = std::atoi(next().c_str());
            if (o.repeats < 1) {
                std::fprintf(stderr, "glint_bench_implicit: --repeats must be 1 or more\n");
                std::exit(2);
            }
        } else if (a == "--resolution") {
            size(&o.width, &o.height);
        } else if (a == "--map-size") {
            size(&o.mapWidth, &o.mapHeight);
        } else if (a == "--csv") {
            o.csv = next();
        } else if (a == "--maps") {
            o.maps = next();
        } else {
            usage(a == "--help" ? 0 : 2);
        }
    }
    return o;
}

struct Contender {
    std::string name;
    im::Method method;
};

/// The methods that apply to the case: every one, the polynomial method where f is a
/// polynomial, the convex search where f is convex, and (with `withAuto`) "auto", resolved by the
/// plugin's rule.
std::vector<Contender> contenders(const cases::MapCase& c, bool withAuto) {
    std::vector<Contender> out = {
        {"interval", im::Method::Interval}, {"bisection", im::Method::Bisection},
        {"sphere", im::Method::Sphere},     {"sphere_relaxed", im::Method::SphereRelaxed},
        {"segment", im::Method::Segment},   {"newton", im::Method::Newton}};
    if (c.base.degree >= 1) out.push_back({"polynomial", im::Method::Polynomial});
    if (c.base.convex) out.push_back({"convex", im::Method::Convex});
    if (withAuto)
        out.push_back({"auto", im::autoMethod(c.base.degree, c.boundDeclared, c.base.convex)});
    return out;
}

struct Measured {
    std::vector<double> seconds;  // per round
    im::EvalCounts counts;        // over one round
    long long missed = 0, wrong = 0, extra = 0, right = 0;
    double sumError = 0, maxError = 0;
};

/// The rays of the surface's view that enter its container.
std::vector<cases::RayCase> cameraRays(const cases::MapCase& c, int w, int h) {
    std::vector<cases::RayCase> rays;
    for (const cases::RayCase& r : cases::viewRays(c, w, h)) {
        double t0, t1;
        if (cases::clip(r.o, r.d, c.lo, c.hi, &t0, &t1)) rays.push_back(r);
    }
    return rays;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Rays per turn of a method (see main): long enough that reading the clock costs under 1%.
constexpr size_t kChunk = 256;

/// Adds the outcomes of rays [begin, end) and their evaluations to `res`.
void tally(const cases::MapCase& c, const std::vector<cases::RayCase>& rays,
           const std::vector<std::optional<im::Crossing>>& ref,
           const std::vector<cases::Traced>& traced, size_t begin, size_t end,
           const im::EvalCounts& counts, Measured* res) {
    res->counts.add(counts);
    for (size_t i = begin; i < end; ++i) {
        cases::Outcome v = cases::judge(rays[i], traced[i], ref[i]);
        res->missed += v == cases::Outcome::Missed;
        res->wrong += v == cases::Outcome::Wrong;
        res->extra += v == cases::Outcome::FalseHit;
        if (v != cases::Outcome::Hit) continue;
        double e = std::abs(traced[i].x.t - ref[i]->t) * glint::length(rays[i].d) / (c.hi - c.lo);
        ++res->right;
        res->sumError += e;
        res->maxError = std::max(res->maxError, e);
    }
}

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

int writeMaps(const Options& o) {
    FILE* out = std::fopen(o.maps.c_str(), "w");
    if (!out) return std::perror(o.maps.c_str()), 1;
    std::fputs("case,method,grid,width,height,rays,right,missed,wrong,false_hit,outcomes\n", out);
    std::printf("\nfailure maps, %dx%d rays per case, against intervals:\n", o.mapWidth,
                o.mapHeight);
    for (const cases::MapCase& c : cases::failureCases(0)) {
        std::vector<cases::RayCase> rays = cases::gridRays(c, o.mapWidth, o.mapHeight);
        std::vector<std::optional<im::Crossing>> ref = cases::references(c, rays);
        for (const Contender& m : contenders(c, false)) {
            std::string letters(rays.size(), ' ');
            long long inBox = 0, right = 0, missed = 0, wrong = 0, falseHit = 0;
            im::EvalCounts counts;
            for (size_t i = 0; i < rays.size(); ++i) {
                cases::Traced r = cases::trace(c, rays[i], m.method, &counts);
                cases::Outcome v = cases::judge(rays[i], r, ref[i]);
                letters[i] = char(v);
                inBox += r.inBox;
                right += r.inBox && !cases::failed(v);
                missed += v == cases::Outcome::Missed;
                wrong += v == cases::Outcome::Wrong;
                falseHit += v == cases::Outcome::FalseHit;
            }
            std::fprintf(out, "%s,%s,%s,%d,%d,%lld,%lld,%lld,%lld,%lld,%s\n",
                         quoted(c.mode).c_str(), m.name.c_str(), quoted(cases::gridAxes(c)).c_str(),
                         o.mapWidth, o.mapHeight, inBox, right, missed, wrong, falseHit,
                         letters.c_str());
            std::printf("  %-40s %-15s missed %6lld  wrong %6lld  false %6lld  of %lld\n",
                        c.mode.c_str(), m.name.c_str(), missed, wrong, falseHit, inBox);
        }
    }
    std::fclose(out);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o = parse(argc, argv);
    FILE* csv = o.csv.empty() ? nullptr : std::fopen(o.csv.c_str(), "w");
    if (!o.csv.empty() && !csv) return std::perror(o.csv.c_str()), 1;
    const char* header =
        "surface,method,resolves_to,rays,us_per_ray,f_per_ray,gradient_per_ray,"
        "interval_per_ray,evals_per_ray,missed,wrong,extra,failure_rate,mean_error,max_error\n";
    if (csv) std::fputs(header, csv);
    std::printf(
        "glint_bench_implicit: first crossings of %dx%d camera rays per surface (those entering "
        "its container), one thread's CPU time, median of %d interleaved rounds; errors against "
        "interval subdivision, hit distances over the container's size\n\n",
        o.width, o.height, o.repeats);
    std::printf("%-30s %-15s %7s %9s %8s %8s %8s %7s %7s %7s %10s %10s\n", "surface", "method",
                "rays", "us/ray", "f/ray", "grad/ray", "intv/ray", "missed", "wrong", "extra",
                "mean err", "max err");
    for (const cases::MapCase& c : cases::benchSurfaces()) {
        std::vector<cases::RayCase> rays = cameraRays(c, o.width, o.height);
        std::vector<std::optional<im::Crossing>> ref = cases::references(c, rays);
        std::vector<Contender> methods = contenders(c, true);
        std::vector<Measured> results(methods.size());
        std::vector<cases::Traced> traced(rays.size());
        for (Measured& r : results) r.seconds.assign(size_t(o.repeats), 0.0);
        // The methods take turns on chunks of rays, in an order that flips every chunk and
        // round, so that a change in the machine's load falls on all of them alike.
        for (int round = 0; round < o.repeats; ++round)
            for (size_t begin = 0; begin < rays.size(); begin += kChunk) {
                size_t end = std::min(rays.size(), begin + kChunk);
                bool flip = (round + begin / kChunk) % 2 == 1;
                for (size_t k = 0; k < methods.size(); ++k) {
                    size_t m = flip ? methods.size() - 1 - k : k;
                    im::EvalCounts counts;
                    double start = cases::threadSeconds();
                    for (size_t i = begin; i < end; ++i)
                        traced[i] = cases::trace(c, rays[i], methods[m].method, &counts);
                    results[m].seconds[size_t(round)] += cases::threadSeconds() - start;
                    // The methods are deterministic: one round's counts and outcomes are all.
                    if (round == 0) tally(c, rays, ref, traced, begin, end, counts, &results[m]);
                }
            }
        double n = double(std::max<size_t>(1, rays.size()));
        for (size_t m = 0; m < methods.size(); ++m) {
            const Measured& r = results[m];
            double us = median(r.seconds) / n * 1e6;
            double mean = r.right ? r.sumError / double(r.right) : 0;
            double failures = double(r.missed + r.wrong + r.extra) / n;
            std::printf(
                "%-30s %-15s %7zu %9.3f %8.1f %8.1f %8.1f %7lld %7lld %7lld %10.3g %10.3g\n",
                c.mode.c_str(), methods[m].name.c_str(), rays.size(), us, double(r.counts.f) / n,
                double(r.counts.gradient) / n, double(r.counts.interval) / n, r.missed, r.wrong,
                r.extra, mean, r.maxError);
            if (csv)
                std::fprintf(
                    csv, "%s,%s,%s,%zu,%.4f,%.2f,%.2f,%.2f,%.2f,%lld,%lld,%lld,%.6g,%.4g,%.4g\n",
                    c.mode.c_str(), methods[m].name.c_str(), im::methodName(methods[m].method),
                    rays.size(), us, double(r.counts.f) / n, double(r.counts.gradient) / n,
                    double(r.counts.interval) / n, double(r.counts.total()) / n, r.missed, r.wrong,
                    r.extra, failures, mean, r.maxError);
        }
    }
    if (csv) std::fclose(csv);
    if (!o.maps.empty()) return writeMaps(o);
    return 0;
}
