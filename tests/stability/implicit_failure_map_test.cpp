// SPDX-License-Identifier: Apache-2.0
// Failure maps of the implicit surface's root finders (plugins/shapes/implicit): for cases
// where a method is known to break -- a non-Lipschitz f, a shell thinner than a step, a
// high-frequency gyroid under POV-Ray's default max_gradient, grazing rays, a pair of roots
// closer than the step, a noise-displaced sphere grazed along its bumps -- the share of rays whose
// first crossing is missed or wrong, against an exact reference where one exists (the analytic
// roots) and against interval subdivision otherwise, with the evaluations and time per ray. The
// cases live in implicit_cases.h, which the bench of tools/chart-implicit shares (its failure-map
// images are of these cases). The suite prints a table of its own. It asserts zero failures for
// interval subdivision against every analytic reference, for every method on an easy distance
// function, for the default on the gyroid and the noise ("auto": segment tracing, on enclosures of
// the slope) and on the root pair ("auto": exact roots); and that the known failures do happen, so
// that the map shows something real.
#include "implicit_cases.h"
#include "stability.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glint::stability {
namespace {

namespace im = glint::implicit;
namespace cases = glint::implicit_cases;
using cases::MapCase;

struct MapRow {
    std::string mode, method;
    Tally tally;
    double fPerRay, gradPerRay, intervalPerRay, microsPerRay;
};
std::vector<MapRow>& mapRows() {
    static std::vector<MapRow> r;
    return r;
}

class MapPrinter : public ::testing::Environment {
  public:
    void TearDown() override {
        if (mapRows().empty()) return;
        std::printf(
            "\n| implicit failure mode | method | failures | f / ray | gradient / ray | "
            "interval / ray | us / ray |\n|---|---|---|---|---|---|---|\n");
        for (const MapRow& r : mapRows()) {
            char rate[64];
            std::snprintf(rate, sizeof rate, "%lld/%lld (%.3g%%)", r.tally.failures, r.tally.trials,
                          100.0 * double(r.tally.failures) / double(std::max(1LL, r.tally.trials)));
            std::printf("| %s | %s | %s | %.1f | %.1f | %.1f | %.2f |\n", r.mode.c_str(),
                        r.method.c_str(), rate, r.fPerRay, r.gradPerRay, r.intervalPerRay,
                        r.microsPerRay);
        }
        std::fflush(stdout);
    }
};
const auto* kMapPrinter = ::testing::AddGlobalTestEnvironment(new MapPrinter);

// Runs every method of `methods` on the case's rays and adds a row per method. Returns the
// tallies by method name.
std::map<std::string, Tally> runCase(
    const MapCase& c, const std::vector<std::pair<std::string, im::Method>>& methods) {
    std::vector<std::optional<im::Crossing>> reference = cases::references(c, c.rays);
    std::map<std::string, Tally> out;
    for (const auto& [name, method] : methods) {
        Tally tally;
        im::EvalCounts counts;
        double start = cases::threadSeconds();
        for (size_t i = 0; i < c.rays.size(); ++i) {
            cases::Traced r = cases::trace(c, c.rays[i], method, &counts);
            if (r.inBox) tally.add(cases::failed(cases::judge(c.rays[i], r, reference[i])));
        }
        double micros = (cases::threadSeconds() - start) * 1e6;
        double n = double(std::max(1LL, tally.trials));
        mapRows().push_back({c.mode, name, tally, double(counts.f) / n, double(counts.gradient) / n,
                             double(counts.interval) / n, micros / n});
        out[name] = tally;
    }
    return out;
}

const std::vector<std::pair<std::string, im::Method>> kAll = {
    {"bisection", im::Method::Bisection},
    {"sphere", im::Method::Sphere},
    {"sphere_relaxed", im::Method::SphereRelaxed},
    {"segment", im::Method::Segment},
    {"newton", im::Method::Newton},
    {"interval", im::Method::Interval}};

TEST(ImplicitFailureMap, NonLipschitzSqrtSlab) {
    auto t = runCase(cases::sqrtSlab(2000), kAll);
    EXPECT_EQ(t["interval"].failures, 0);
    EXPECT_GT(t["sphere"].failures, t["sphere"].trials / 2);  // the bound's failure is real
}

TEST(ImplicitFailureMap, ShellThinnerThanTheStep) {
    auto t = runCase(cases::thinShell(2000), kAll);
    EXPECT_EQ(t["interval"].failures, 0);
    EXPECT_GT(t["newton"].failures, 0);
}

TEST(ImplicitFailureMap, HighFrequencyGyroid) {
    // POV-Ray's default max_gradient 1.1 given, and the built-in's own bound (the default,
    // "auto": segment tracing).
    auto tl = runCase(cases::gyroid(1000, false), {{"bisection", im::Method::Bisection},
                                                   {"sphere", im::Method::Sphere},
                                                   {"segment", im::Method::Segment}});
    EXPECT_GT(tl["sphere"].failures, 0);
    auto to = runCase(cases::gyroid(1000, true), {{"bisection", im::Method::Bisection},
                                                  {"sphere", im::Method::Sphere},
                                                  {"sphere_relaxed", im::Method::SphereRelaxed},
                                                  {"segment (auto)", im::Method::Segment},
                                                  {"newton", im::Method::Newton}});
    EXPECT_EQ(to["segment (auto)"].failures, 0);
}

TEST(ImplicitFailureMap, GrazingRays) {
    auto tb = runCase(cases::grazingBlob(1000), kAll);
    EXPECT_EQ(tb["interval"].failures, 0);
    // The superellipsoid is convex: the convex search ("auto" there) against the reference.
    std::vector<std::pair<std::string, im::Method>> methods = kAll;
    methods.emplace_back("convex (auto)", im::Method::Convex);
    auto ts = runCase(cases::grazingSuperellipsoid(1000), methods);
    EXPECT_EQ(ts["convex (auto)"].failures, 0);
}

TEST(ImplicitFailureMap, RootsCloserThanTheStep) {
    // Exact root isolation and intervals resolve the pair; sampled Newton steps over it to the
    // plane behind, a wrong root rather than a miss.
    std::vector<std::pair<std::string, im::Method>> methods = kAll;
    methods.emplace_back("polynomial (auto)", im::Method::Polynomial);
    cases::MapCase c = cases::closeRoots(2000);
    ASSERT_EQ(c.base.degree, 5);
    auto t = runCase(c, methods);
    EXPECT_EQ(t["polynomial (auto)"].failures, 0);
    EXPECT_GT(t["newton"].failures, t["newton"].trials / 10);
}

TEST(ImplicitFailureMap, BarthSextic) {
    // The polynomial method against the interval reference, and Newton's sampling.
    auto t = runCase(cases::barth(2000), {{"polynomial", im::Method::Polynomial},
                                          {"newton", im::Method::Newton},
                                          {"interval", im::Method::Interval}});
    EXPECT_EQ(t["polynomial"].failures, 0);
}

TEST(ImplicitFailureMap, NoiseDisplacedSphere) {
    auto t = runCase(cases::noiseSphere(2000), {{"bisection", im::Method::Bisection},
                                                {"sphere", im::Method::Sphere},
                                                {"sphere_relaxed", im::Method::SphereRelaxed},
                                                {"segment (auto)", im::Method::Segment},
                                                {"newton", im::Method::Newton}});
    EXPECT_EQ(t["segment (auto)"].failures, 0);
    // The others claim no guarantee here; with the true bound they miss only bumps thinner
    // along the ray than `accuracy` (the tracers' probe, bisection's floor) or than `step`
    // (Newton's samples), which grazing rays meet: at most 1% of the rays.
    for (const char* m : {"bisection", "sphere", "sphere_relaxed", "newton"})
        EXPECT_LE(t[m].failures, t[m].trials / 100) << m;
}

TEST(ImplicitFailureMap, EasySphereEveryMethodRight) {
    for (const auto& [name, tally] : runCase(cases::easySphere(2000), kAll))
        EXPECT_EQ(tally.failures, 0) << name;
}

}  // namespace
}  // namespace glint::stability
