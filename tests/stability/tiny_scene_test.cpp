// SPDX-License-Identifier: Apache-2.0
// A whole scene of tiny objects far from the origin, written by its own positions: two spheres of
// radius 1e-4 whose centres are 2.2e-4 apart, floating 1e-5 above a 2e-5-thick box, all 1e4
// from the origin, where a float ulp (1e-3) is ten times a sphere. In world render space with
// float scene values the box's corners round to the same float and the scene is refused (and
// were it read, every sphere would collapse onto one point); in camera render space, values
// kept in double and shapes moved to a pivot near the camera, every ray must find what exact
// arithmetic finds. The checks are exact classifications against long-double references:
// - rays aimed inside a sphere hit that sphere, within the hit's error box of its surface;
// - rays through the 2e-5 gap between the spheres hit neither;
// - rays aimed at the box top away from the spheres hit the box top, within its error box;
// - box points inside a sphere's shadow core are shadowed, points far from both are lit.
#include "stability.h"

#include <gtest/gtest.h>

#include <cmath>

namespace glint::stability {
namespace {

using Real = long double;

constexpr double kC = 10000;         // where everything is
constexpr double kR = 1e-4;          // sphere radius
constexpr double kHalfGap = 1.1e-4;  // centre x offsets
constexpr double kLift = 1.1e-4;     // centre height above the box top (1e-5 clearance)
const Vec3d kSphere[2] = {{kC - kHalfGap, kC + kLift, kC}, {kC + kHalfGap, kC + kLift, kC}};
const Vec3d kEye{kC, kC + 3e-4, kC + 8e-4};
const Vec3d kLight{kC + 3e-4, kC + 2e-3, kC + 6e-4};

std::string sceneJson(const std::string& renderSpace) {
    char buf[2048];
    std::snprintf(buf, sizeof buf,
                  R"({"render": {"resolution": [64, 48], "render_space": "%s"},
  "camera": {"type": "perspective", "position": [%.17g, %.17g, %.17g],
             "look_at": [%.17g, %.17g, %.17g], "fov": 40},
  "lights": [{"type": "point", "position": [%.17g, %.17g, %.17g]}],
  "shapes": [
    {"type": "box", "min": [%.17g, %.17g, %.17g], "max": [%.17g, %.17g, %.17g]},
    {"type": "sphere", "center": [%.17g, %.17g, %.17g], "radius": %.17g},
    {"type": "sphere", "center": [%.17g, %.17g, %.17g], "radius": %.17g}]})",
                  renderSpace.c_str(), kEye.x, kEye.y, kEye.z, kC, kC + 1e-4, kC, kLight.x,
                  kLight.y, kLight.z, kC - 4e-4, kC - 2e-5, kC - 4e-4, kC + 4e-4, kC, kC + 4e-4,
                  kSphere[0].x, kSphere[0].y, kSphere[0].z, kR, kSphere[1].x, kSphere[1].y,
                  kSphere[1].z, kR);
    return buf;
}

struct Trial {
    std::unique_ptr<SceneDescription> desc;
    std::unique_ptr<EmbreeScene> accel;
};

Real dist(const Vec3d& a, Real x, Real y, Real z) {
    Real dx = x - a.x, dy = y - a.y, dz = z - a.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The hit of a ray from the eye towards world point `target`, and the hit point in world space
// (long double: render space is a translation of it).
struct Shot {
    bool got = false;
    SurfaceHit hit;
    Real x = 0, y = 0, z = 0;
    Real errorNorm = 0;
};

Shot shoot(const Trial& t, const Vec3d& target, const Vec3d& from = kEye) {
    const Transform& rfw = t.desc->renderFromWorld;
    Ray ray{Vec3f(rfw.point(from)), Vec3f(rfw.vector(target - from))};
    Shot s;
    s.got = t.accel->intersect(ray, 1e30f, &s.hit);
    if (!s.got) return s;
    Vec3d back = rfw.inverse().point(Vec3d(0, 0, 0));  // world position of the render origin
    s.x = Real(back.x) + s.hit.p.x;
    s.y = Real(back.y) + s.hit.p.y;
    s.z = Real(back.z) + s.hit.p.z;
    Vec3f e = s.hit.pError;
    s.errorNorm = std::sqrt(Real(e.x) * e.x + Real(e.y) * e.y + Real(e.z) * e.z);
    return s;
}

bool onSphere(const Shot& s, int k) {
    return s.got && std::abs(dist(kSphere[k], s.x, s.y, s.z) - Real(kR)) <= s.errorNorm;
}

// Counts the failures of every check on one scene; `trials` counts the checks.
constexpr long long kChecks = 2 * 200 + 100 + 200 + 2 * 50 + 2;
void runChecks(const Trial& t, std::mt19937& rng, Tally* tally) {
    std::uniform_real_distribution<double> u(-1, 1);
    // Aimed inside each sphere, on its camera-facing half: the first hit is that sphere.
    for (int k = 0; k < 2; ++k)
        for (int i = 0; i < 200;) {
            Vec3d dir{u(rng), u(rng), u(rng)};
            if (dot(dir, kEye - kSphere[k]) < 0) dir = -dir;
            double len = length(dir);
            if (!(len > 0.1 && len <= 1)) continue;
            ++i;
            Vec3d target = kSphere[k] + dir * (0.8 * kR);
            tally->add(!onSphere(shoot(t, target), k));
        }
    // Through the gap between the spheres, at the height of their centres: neither is hit.
    for (int i = 0; i < 100; ++i) {
        Vec3d target{kC, kC + kLift + 0.5 * kR * u(rng), kC};
        Shot s = shoot(t, target);
        tally->add(onSphere(s, 0) || onSphere(s, 1));
    }
    // The box top in front of the spheres: hit on the plane y = kC within the error box.
    SurfaceHit lit[2];
    for (int i = 0; i < 200; ++i) {
        Vec3d target{kC + 3.5e-4 * u(rng), kC, kC + 2.5e-4 + 1.4e-4 * u(rng)};
        Shot s = shoot(t, target);
        bool ok = s.got && std::abs(s.y - Real(kC)) <= s.errorNorm;
        tally->add(!ok);
        if (ok) lit[i % 2] = s.hit;
    }
    // Shadows: where the line from the light through a sphere's centre meets the box top, the
    // box is in that sphere's shadow core; the front corner region sees the light.
    const Transform& rfw = t.desc->renderFromWorld;
    Vec3f light(rfw.point(kLight));
    for (int k = 0; k < 2; ++k) {
        Vec3d toCentre = kSphere[k] - kLight;
        double s = (kC - kLight.y) / toCentre.y;
        Vec3d core = kLight + toCentre * s;
        for (int i = 0; i < 50; ++i) {
            // Within a fifth of a radius of the core's centre: far inside the umbra. The sphere
            // hides it from the camera, so the box is hit from just above it, under the sphere
            // (which floats 1e-5 over the box).
            Vec3d target{core.x + 0.2 * kR * u(rng), kC, core.z + 0.2 * kR * u(rng)};
            Shot shot = shoot(t, target, target + Vec3d{0, 5e-6, 5e-6});
            if (!shot.got || std::abs(shot.y - Real(kC)) > shot.errorNorm) {
                tally->add(true);  // the box top was not even hit
                continue;
            }
            tally->add(!t.accel->transmittance(shot.hit.spawnRayTo(light), 1).isBlack());
        }
    }
    for (const SurfaceHit& h : lit)
        tally->add(t.accel->transmittance(h.spawnRayTo(light), 1) != Colour(1.f));
}

TEST(Stability, TinySceneFarFromTheOrigin) {
    Tally tally[2];  // [0]: world render space, float values (before); [1]: camera render space
    const char* spaces[2] = {"world", "camera"};
    for (int m = 0; m < 2; ++m) {
        std::mt19937 rng(41);
        Trial t;
        try {
            t.desc = std::make_unique<SceneDescription>(
                test::loadScene(sceneJson(spaces[m]), ".", std::nullopt));
            t.accel = std::make_unique<EmbreeScene>(*t.desc);
        } catch (const Error& e) {
            // Refused: every check fails.
            ASSERT_EQ(m, 0) << "camera render space refused the scene: " << e.what();
            tally[m].trials = tally[m].failures = kChecks;
            continue;
        }
        runChecks(t, rng, &tally[m]);
        EXPECT_EQ(tally[m].trials, kChecks);
    }
    // The table's naive column holds world render space, its robust column camera render space.
    report("tiny scene (1e-4) at 1e4", "2 spheres + box (world vs camera render space)",
           PerMethod<Tally>{tally[0], tally[1]});
    EXPECT_EQ(tally[1].failures, 0);
}

// The spheres are distinct and where they were written: the ray through each centre hits its
// own sphere and not the other (a collapsed scene would put both on one point), and the scene
// renders without a NaN.
TEST(Stability, TinySceneKeepsItsShape) {
    Trial t;
    t.desc =
        std::make_unique<SceneDescription>(test::loadScene(sceneJson("camera"), ".", std::nullopt));
    t.accel = std::make_unique<EmbreeScene>(*t.desc);
    for (int k = 0; k < 2; ++k) {
        Shot s = shoot(t, kSphere[k]);
        ASSERT_TRUE(s.got);
        EXPECT_TRUE(onSphere(s, k)) << k;
        EXPECT_FALSE(onSphere(s, 1 - k)) << k;
    }
    EXPECT_EQ(test::render(*t.desc).nonFiniteSamples, 0u);
}

}  // namespace
}  // namespace glint::stability
