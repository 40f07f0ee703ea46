// SPDX-License-Identifier: Apache-2.0
// The bicubic patch's numerics (plugins/shapes/bezier): crossings of Newton's method and Bezier
// clipping against closed forms -- a plane and a saddle embedded as bicubics, whose crossings
// are the roots of a linear and a quadratic in t, and a patch folded over itself, whose
// crossings are the roots of a cubic -- every crossing found, each within its own error bound;
// exact partials and normals against finite differences and at a collapsed edge; the
// tessellation's shared edges and its sag bound.
#include "bezier/clipping.h"
#include "bezier/newton.h"
#include "bezier/solid.h"
#include "bezier/tessellate.h"
#include "bezier_cases.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace glint::bezier {
namespace {

using Real = long double;

// A patch from a function of (u, v) that is bilinear in each coordinate: a bilinear map's
// Bernstein coefficients are its values at (j / 3, i / 3) (degree elevation), so the bicubic
// is exactly that surface.
template <typename F>
Patch bilinearPatch(F f) {
    Patch p;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) p.P[i][j] = f(double(j) / 3, double(i) / 3);
    return p;
}

using bezier_cases::Exact;

enum class Which { Newton, Clipping };

std::vector<Crossing> crossings(Which w, const PatchData& pd, const RayD& r,
                                Counters* c = nullptr) {
    Counters scratch;
    if (w == Which::Newton) {
        PatchHierarchy h(pd, {});
        return newtonCrossings(pd, h, r, 0, 1e30, {}, c ? c : &scratch);
    }
    return clippingCrossings(pd, r, 0, 1e30, {}, c ? c : &scratch);
}

// Every exact crossing found once, its point within the crossing's error box.
void expectCrossings(const std::vector<Crossing>& got, const std::vector<Exact>& want,
                     const RayD& r, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t k = 0; k < want.size(); ++k) {
        for (int i = 0; i < 3; ++i) {
            Real q = Real(r.o[i]) + want[k].t * Real(r.d[i]);
            EXPECT_LE(std::abs(Real(got[k].sp.p[i]) - q), Real(got[k].pError[i]))
                << what << " crossing " << k << " axis " << i;
        }
        // Error boxes far smaller than the patch (of size 1), even at grazing incidence,
        // where they grow as 1 / cos: a wrong root would lie outside them.
        EXPECT_LT(maxComponent(got[k].pError), 1e-9) << what;
        EXPECT_NEAR(double(got[k].u), double(want[k].u), 1e-9) << what;
        EXPECT_NEAR(double(got[k].v), double(want[k].v), 1e-9) << what;
    }
}

TEST(Bezier, PlaneKnownT) {
    // p(u, v) = (2u - 1, 3v - 1, 0.5 u - 0.25 v + 0.2): a plane, linear in u and v.
    auto f = [](double u, double v) {
        return Vec3d{2 * u - 1, 3 * v - 1, 0.5 * u - 0.25 * v + 0.2};
    };
    PatchData pd = makePatchData(bilinearPatch(f));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(0, 1), S(-1, 1);
    int hits = 0;
    for (int n = 0; n < 400; ++n) {
        Real u = U(rng), v = U(rng);
        Vec3d target = f(double(u), double(v));
        Vec3d o{S(rng) * 3, S(rng) * 3, n % 2 ? 4.0 : -4.0};
        RayD r{o, target - o};
        // o + t d on the plane: x = 2u - 1, y = 3v - 1 give u, v; then z gives t, linear.
        Real dx = r.d.x, dy = r.d.y, dz = r.d.z;
        Real t = (Real(0.2) + Real(0.5) * (Real(o.x) + 1) / 2 - Real(0.25) * (Real(o.y) + 1) / 3 -
                  Real(o.z)) /
                 (dz - Real(0.25) * dx + Real(0.25) * dy / 3);
        Real eu = (Real(o.x) + t * dx + 1) / 2, ev = (Real(o.y) + t * dy + 1) / 3;
        std::vector<Exact> want;
        if (eu >= 0 && eu <= 1 && ev >= 0 && ev <= 1) want.push_back({t, eu, ev});
        hits += int(want.size());
        expectCrossings(crossings(Which::Newton, pd, r), want, r, "newton");
        expectCrossings(crossings(Which::Clipping, pd, r), want, r, "clipping");
    }
    EXPECT_GT(hits, 300);
}

TEST(Bezier, CrossingOnSharedCellCornersIsFoundOnce) {
    // Rays through corners the hierarchy's cells share (u, v multiples of 1/8): every cell
    // around the corner finds the crossing on its edge, and the merge keeps one.
    auto f = [](double u, double v) { return Vec3d{2 * u - 1, 3 * v - 1, 0.5 * u - 0.25 * v}; };
    PatchData pd = makePatchData(bilinearPatch(f));
    for (double u : {0.5, 0.25, 0.375})
        for (double v : {0.5, 0.625, 0.125}) {
            Vec3d target = f(u, v), o = target + Vec3d{0.3, -0.2, 2};
            RayD r{o, target - o};
            for (Which w : {Which::Newton, Which::Clipping}) {
                std::vector<Crossing> xs = crossings(w, pd, r);
                ASSERT_EQ(xs.size(), 1u) << u << " " << v;
                EXPECT_NEAR(xs[0].t, 1, 1e-12);
            }
        }
}

// The saddle (bezier_cases.h): o + t d meets it where a quadratic in t vanishes; a ray can
// cross it twice.
using bezier_cases::saddleCrossings;
using bezier_cases::saddlePoint;

TEST(Bezier, SaddleBothCrossings) {
    PatchData pd = makePatchData(bezier_cases::saddlePatch());
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> U(0.02, 0.98), S(-1, 1);
    int twice = 0;
    for (int n = 0; n < 400; ++n) {
        // Rays through a point of the saddle, from all around it: some cross it twice.
        Vec3d target = saddlePoint(U(rng), U(rng));
        Vec3d o = target + normalize(Vec3d{S(rng), S(rng), S(rng)}) * 3.0;
        RayD r{o, target - o};
        std::vector<Exact> want = saddleCrossings(r);
        // A root at the domain's edge is one only a rounding decides: leave those out.
        bool edge = false;
        for (const Exact& e : want) edge = edge || std::min({e.u, 1 - e.u, e.v, 1 - e.v}) < 1e-9L;
        if (edge) continue;
        twice += want.size() == 2;
        expectCrossings(crossings(Which::Newton, pd, r), want, r, "newton");
        expectCrossings(crossings(Which::Clipping, pd, r), want, r, "clipping");
    }
    EXPECT_GT(twice, 20);
}

TEST(Bezier, NewtonStartInTheSaddle) {
    // Horizontal rays just above and below the saddle point, where the tangent plane is
    // horizontal: Newton started at the cell corner (0.5, 0.5) of the hierarchy meets a
    // Jacobian that vanishes there. The hierarchy's cells there are split by their normal
    // cones instead; every crossing must be found.
    PatchData pd = makePatchData(bezier_cases::saddlePatch());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> S(-1, 1), H(-1e-3, 1e-3);
    for (int n = 0; n < 300; ++n) {
        double a = S(rng) * 3.14159;
        Vec3d dir{std::cos(a), std::sin(a), 0};
        Vec3d through{0.5 + 0.01 * S(rng), 0.5 + 0.01 * S(rng), H(rng)};
        RayD r{through - dir * 2.0, dir};
        std::vector<Exact> want = saddleCrossings(r);
        expectCrossings(crossings(Which::Newton, pd, r), want, r, "newton");
        expectCrossings(crossings(Which::Clipping, pd, r), want, r, "clipping");
    }
}

TEST(Bezier, NewtonGrazingRaysFindBothCrossings) {
    // Rays from a point of the saddle along a tangent, tilted into the surface by 1e-6 to 1e-3
    // rad: two crossings a hair apart (or none, tilted out). Newton's deepest cells still fold
    // over such rays; there it clips, and must find every crossing (it found half before).
    PatchData pd = makePatchData(bezier_cases::saddlePatch());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(0.1, 0.9), S(-1, 1), E(0, 1);
    int rays = 0, twice = 0;
    long long clipped = 0;
    while (rays < 300) {
        Vec3d target = saddlePoint(U(rng), U(rng));
        // Su x Sv of the saddle at the target.
        Vec3d n =
            normalize(cross(Vec3d{1, 0, 4 * (target.y - 0.5)}, Vec3d{0, 1, 4 * (target.x - 0.5)}));
        Vec3d tangent = normalize(cross(n, normalize(Vec3d{S(rng), S(rng), S(rng)})));
        double tilt = std::pow(10.0, -6 + 3 * E(rng)) * (S(rng) < 0 ? -1 : 1);
        Vec3d d = normalize(tangent - n * tilt);
        RayD r{target - d * 1.5, d};
        std::vector<Exact> want = saddleCrossings(r);
        bool edge = false;
        for (const Exact& e : want) edge = edge || std::min({e.u, 1 - e.u, e.v, 1 - e.v}) < 1e-9L;
        if (edge) continue;
        ++rays;
        twice += want.size() == 2;
        Counters c;
        std::vector<Crossing> got = crossings(Which::Newton, pd, r, &c);
        clipped += c.clipped;
        ASSERT_EQ(got.size(), want.size()) << "tilt " << tilt;
        for (size_t k = 0; k < want.size(); ++k)
            for (int i = 0; i < 3; ++i) {
                Real q = Real(r.o[i]) + want[k].t * Real(r.d[i]);
                EXPECT_LE(std::abs(Real(got[k].sp.p[i]) - q), Real(got[k].pError[i]));
                // At grazing incidence the box grows as the residual over the cosine, but stays
                // well under the crossings' separation (about the tilt over the curvature, 4):
                // the other root would lie outside it.
                EXPECT_LT(got[k].pError[i], 1e-7);
            }
    }
    EXPECT_GT(twice, 100);
    EXPECT_GT(clipped, 0);  // the fallback is what finds them
}

TEST(Bezier, FoldedPatchAllCrossings) {
    // The patch folded over itself (bezier_cases.h): a ray along z meets it where x(u) = x0, up
    // to three times.
    PatchData pd = makePatchData(bezier_cases::foldedPatch());
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> X(0.05, 0.6), Y(0.05, 0.95);
    int triple = 0;
    for (int n = 0; n < 200; ++n) {
        bezier_cases::PatchRay pr = bezier_cases::foldRay(X(rng), Y(rng));
        triple += pr.exact.size() == 3;
        expectCrossings(crossings(Which::Newton, pd, pr.ray), pr.exact, pr.ray, "newton");
        expectCrossings(crossings(Which::Clipping, pd, pr.ray), pr.exact, pr.ray, "clipping");
    }
    EXPECT_GT(triple, 100);
}

TEST(Bezier, PartialsAgainstFiniteDifferences) {
    Patch p;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> S(-1, 1);
    for (auto& row : p.P)
        for (Vec3d& q : row) q = {S(rng), S(rng), S(rng)};
    const double h = 1e-5;
    for (int n = 0; n < 50; ++n) {
        double u = 0.1 + 0.8 * (S(rng) + 1) / 2, v = 0.1 + 0.8 * (S(rng) + 1) / 2;
        SurfacePoint sp = evaluate(p, u, v);
        Vec3d fu = (evaluate(p, u + h, v).p - evaluate(p, u - h, v).p) / (2 * h);
        Vec3d fv = (evaluate(p, u, v + h).p - evaluate(p, u, v - h).p) / (2 * h);
        Vec3d fuv = (evaluate(p, u, v + h).dpdu - evaluate(p, u, v - h).dpdu) / (2 * h);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(sp.dpdu[i], fu[i], 1e-7);
            EXPECT_NEAR(sp.dpdv[i], fv[i], 1e-7);
            EXPECT_NEAR(sp.dpduv[i], fuv[i], 1e-6);
        }
    }
}

TEST(Bezier, CollapsedEdgeNormalIsTheLimit) {
    // A cone-like patch whose row v = 0 collapses to the apex (0, 0, 1): Su vanishes there, and
    // the normal must be the limit of the normals from inside.
    Patch p;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) {
            double r = double(i) / 3, a = double(j) / 3 * 1.2;
            p.P[i][j] = {r * std::cos(a), r * std::sin(a), 1 - r};
        }
    Vec3d m = magnitude(p);
    for (double u : {0.2, 0.5, 0.8}) {
        Vec3d n0 = normalize(normal(evaluate(p, u, 0), m));
        Vec3d n1 = normalize(normal(evaluate(p, u, 1e-6), m));
        EXPECT_GT(dot(n0, n1), 1 - 1e-5) << u;
    }
}

TEST(Bezier, TessellationSharesEdgesAndHoldsItsSag) {
    // Two patches sharing an edge, the second's parametrisation running the other way along it.
    Patch a;
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> S(-0.3, 0.3);
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j) a.P[i][j] = {double(j) + S(rng), double(i) + S(rng), S(rng)};
    Patch b;
    for (size_t i = 0; i < 4; ++i)
        for (size_t j = 0; j < 4; ++j)
            b.P[i][j] = j == 0 ? a.P[3 - i][3]
                               : Vec3d{3 + double(j) + S(rng), 3 - double(i) + S(rng), S(rng)};
    HierarchySettings hs;
    hs.uSteps = hs.vSteps = 3;
    Tessellation t = tessellate({makePatchData(a), makePatchData(b)}, hs);
    size_t n = size_t(t.uCells) + 1;
    size_t perPatch = n * n;
    for (size_t k = 0; k < n; ++k) {
        Vec3d ea = t.positions[k * n + (n - 1)];             // a: u = 1, v = k / N
        Vec3d eb = t.positions[perPatch + (n - 1 - k) * n];  // b: u = 0, v = 1 - k / N
        EXPECT_EQ(ea, eb) << k;
    }
    // The sag bound: points of the patch inside a cell against the plane of its triangle.
    for (int trial = 0; trial < 200; ++trial) {
        int ci = int(rng() % uint32_t(t.uCells)), cj = int(rng() % uint32_t(t.vCells));
        double su = std::uniform_real_distribution<double>(0, 1)(rng);
        double sv = std::uniform_real_distribution<double>(0, su)(rng);  // first triangle
        double u = (ci + su) / t.uCells, v = (cj + sv) / t.vCells;
        auto at = [&](int i, int j) { return t.positions[size_t(j) * n + size_t(i)]; };
        Vec3d p0 = at(ci, cj), p1 = at(ci + 1, cj), p2 = at(ci + 1, cj + 1);
        // Barycentric point of (su, sv) in the triangle (0,0), (1,0), (1,1).
        Vec3d q = p0 + (p1 - p0) * (su - sv) + (p2 - p0) * sv;
        EXPECT_LE(length(evaluate(a, u, v).p - q), t.sag);
    }
}

TEST(Bezier, FlatnessStopsTheHierarchy) {
    // A plane has no sag: any positive flatness keeps it one cell; 0 splits to the steps.
    PatchData pd = makePatchData(bilinearPatch([](double u, double v) {
        return Vec3d{u, v, 0.3 * u + 0.1 * v};
    }));
    HierarchySettings hs;
    EXPECT_EQ(PatchHierarchy(pd, hs).leaves().size(), 64u);
    hs.flatness = 1e-9;
    EXPECT_EQ(PatchHierarchy(pd, hs).leaves().size(), 1u);
    PatchData curved = makePatchData(bezier_cases::saddlePatch());
    // The saddle's sag over a cell of hu x hv is at most 0.5 * 2 * 4 hu hv (Suv = 4, Suu =
    // Svv = 0): flatness 0.3 needs hu hv <= 0.075, 4 x 4 cells; 0.1 needs 0.025, 8 x 8.
    hs.flatness = 0.3;
    EXPECT_EQ(PatchHierarchy(curved, hs).leaves().size(), 16u);
    hs.flatness = 0.1;
    EXPECT_EQ(PatchHierarchy(curved, hs).leaves().size(), 64u);
}

// The cushion of scenes/cushion.json: the cube [-1, 1]^3 whose faces y = +-1 bulge to
// y = +-(1 + bulge (1 - x^2)(1 - z^2)), six patches meeting edge to edge, each with u along
// its first free axis and v along its second, so some face out of the volume and some in.
// Bernstein coefficients: 4u(1 - u) = 1 - x^2 has (0, 4/3, 4/3, 0) in degree 3.
std::vector<PatchData> cushion(double bulge) {
    const double c[4] = {0, 4.0 / 3, 4.0 / 3, 0}, x[4] = {-1, -1.0 / 3, 1.0 / 3, 1};
    std::vector<PatchData> out;
    for (int f = 0; f < 6; ++f) {
        Patch p;
        for (size_t i = 0; i < 4; ++i)
            for (size_t j = 0; j < 4; ++j) {
                double y = 1 + bulge * c[i] * c[j];
                const Vec3d pts[6] = {{x[j], y, x[i]},  {x[j], -y, x[i]}, {1, x[j], x[i]},
                                      {-1, x[j], x[i]}, {x[j], x[i], 1},  {x[j], x[i], -1}};
                p.P[i][j] = pts[f];
            }
        out.push_back(makePatchData(p));
    }
    return out;
}
bool insideCushion(const Vec3d& p, double bulge) {
    return std::abs(p.x) < 1 && std::abs(p.z) < 1 &&
           std::abs(p.y) < 1 + bulge * (1 - p.x * p.x) * (1 - p.z * p.z);
}

TEST(BezierSolid, CushionIsClosedAndOrientedOutward) {
    std::vector<PatchData> patches = cushion(0.5);
    std::vector<int8_t> orientation;
    ASSERT_EQ(orientClosedMesh(patches, &orientation), "");
    ASSERT_EQ(orientation.size(), 6u);
    for (size_t k = 0; k < 6; ++k) {
        // At the centre of each face its turned normal points away from the cube's centre.
        SurfacePoint sp = evaluate(patches[k].patch, 0.5, 0.5);
        EXPECT_GT(orientation[k] * dot(cross(sp.dpdu, sp.dpdv), sp.p), 0) << k;
    }
    // Top and bottom are written alike, so one of them is turned: x cross z is -y.
    EXPECT_EQ(orientation[0], -1);
    EXPECT_EQ(orientation[1], 1);
}

TEST(BezierSolid, InsideAgainstTheClosedForm) {
    const double bulge = 0.5;
    std::vector<PatchData> patches = cushion(bulge);
    std::vector<int8_t> orientation;
    ASSERT_EQ(orientClosedMesh(patches, &orientation), "");
    std::vector<PatchHierarchy> hierarchies;
    hierarchies.reserve(patches.size());
    for (const PatchData& pd : patches) hierarchies.emplace_back(pd, HierarchySettings{});
    auto newtonOf = [&](size_t k, const RayD& r, double lo, double hi) {
        Counters c;
        return newtonCrossings(patches[k], hierarchies[k], r, lo, hi, {}, &c);
    };
    auto clippingOf = [&](size_t k, const RayD& r, double lo, double hi) {
        Counters c;
        return clippingCrossings(patches[k], r, lo, hi, {}, &c);
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1.7, 1.7), F(0.02, 0.98), E(-1, 1);
    int in = 0, wrongNewton = 0, wrongClipping = 0, n = 0;
    auto check = [&](const Vec3d& p) {
        bool want = insideCushion(p, bulge);
        in += want;
        ++n;
        wrongNewton += insideClosedMesh(patches, orientation, p, newtonOf) != want;
        wrongClipping += insideClosedMesh(patches, orientation, p, clippingOf) != want;
    };
    // Anywhere around it...
    for (int i = 0; i < 1500; ++i) check({U(rng), U(rng), U(rng)});
    // ...and a hair (1e-9, some million roundings) off its faces on either side, near edges
    // and corners too, where probe rays run close to the patches' shared edges.
    for (int i = 0; i < 1500; ++i) {
        size_t k = size_t(i % 6);
        // Every other point 1e-6 of the parameter from an edge of its patch.
        double u = i % 2 ? F(rng) : i % 4 < 2 ? 1e-6 * F(rng) : 1 - 1e-6 * F(rng);
        SurfacePoint sp = evaluate(patches[k].patch, u, F(rng));
        Vec3d out = normalize(cross(sp.dpdu, sp.dpdv)) * double(orientation[k]);
        check(sp.p + out * (E(rng) < 0 ? -1e-9 : 1e-9));
    }
    // Points whose first probe ray runs through an edge or a corner, where two or three
    // patches meet: it finds that crossing on each of them, or on none.
    const Vec3d dir = probeDirections()[0];
    for (int i = 0; i < 600; ++i) {
        Vec3d q{i % 3 ? 1.0 : -1.0, i % 5 ? 1.0 : -1.0, E(rng)};  // an edge along z...
        if (i % 4 == 1) q = {q.z, q.x, q.y};                      // ...or along x, y
        if (i % 4 == 2) q = {q.y, q.z, q.x};
        if (i % 4 == 3) q.z = q.z < 0 ? -1 : 1;  // a corner
        check(q - dir * (0.05 + 2 * F(rng)));
    }
    EXPECT_GT(in, n / 5);
    EXPECT_LT(in, n * 4 / 5);
    EXPECT_EQ(wrongNewton, 0);
    EXPECT_EQ(wrongClipping, 0);
}

TEST(BezierSolid, OpenOrDegenerateMeshesAreRefused) {
    std::vector<int8_t> o;
    std::vector<PatchData> open = cushion(0.5);
    open.pop_back();
    EXPECT_NE(orientClosedMesh(open, &o).find("is shared with no other patch"), std::string::npos);
    std::vector<PatchData> triple = cushion(0.5);
    triple.push_back(triple[2]);
    EXPECT_NE(orientClosedMesh(triple, &o).find("is shared by 3 patches"), std::string::npos);
    // One control point on an edge off by an ulp: that edge no longer matches its neighbour's.
    std::vector<PatchData> cracked = cushion(0.5);
    Patch p = cracked[2].patch;
    p.P[0][1].x = std::nextafter(p.P[0][1].x, 2.0);
    cracked[2] = makePatchData(p);
    std::string crack = orientClosedMesh(cracked, &o);
    EXPECT_NE(crack.find("is shared with no other patch"), std::string::npos) << crack;
    EXPECT_NE(crack.find("patch "), std::string::npos) << crack;
    std::vector<PatchData> two = cushion(0.5), moved = cushion(0.5);
    for (PatchData& pd : moved) {
        Patch q = pd.patch;
        for (auto& row : q.P)
            for (Vec3d& v : row) v.x += 5;
        two.push_back(makePatchData(q));
    }
    EXPECT_NE(orientClosedMesh(two, &o).find("more than one closed surface"), std::string::npos);
    // A square and its double back to back: closed, but no volume.
    Patch sq = bilinearPatch([](double u, double v) { return Vec3d{u, v, 0}; });
    EXPECT_NE(orientClosedMesh({makePatchData(sq), makePatchData(sq)}, &o).find("no volume"),
              std::string::npos);
    EXPECT_EQ(orientClosedMesh(cushion(0.5), &o), "");
}

}  // namespace
}  // namespace glint::bezier
