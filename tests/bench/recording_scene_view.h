// SPDX-License-Identifier: Apache-2.0
// A SceneView that forwards every query to an EmbreeScene and logs it, per thread, so that
// glint_bench can replay exactly the rays an integrator traced through bare Embree. It lives with
// the benchmark so that the renderer's own queries carry no recording cost.
#pragma once

#include "accel/embree_scene.h"

#include <glint/scene.h>

#include <tbb/enumerable_thread_specific.h>

#include <vector>

namespace glint::bench {

/// A query as an integrator made it.
struct RecordedRay {
    Ray ray;
    float tMax;
    bool shadow;  // a transmittance() query (rtcOccluded1), else intersect() (rtcIntersect1)
};

class RecordingSceneView final : public SceneView {
  public:
    explicit RecordingSceneView(const EmbreeScene& scene) : scene_(scene) {}

    bool intersect(const Ray& ray, float tMax, SurfaceHit* hit) const override {
        log_.local().push_back({ray, tMax, false});
        return scene_.intersect(ray, tMax, hit);
    }
    Colour transmittance(const Ray& ray, float tMax) const override {
        log_.local().push_back({ray, tMax, true});
        return scene_.transmittance(ray, tMax);
    }
    std::span<const Light* const> lights() const override { return scene_.lights(); }
    Bounds3f bounds() const override { return scene_.bounds(); }
    Colour background(const Ray& ray) const override { return scene_.background(ray); }
    Colour ambientLight() const override { return scene_.ambientLight(); }

    /// Every query logged so far, thread by thread, and a fresh log.
    std::vector<RecordedRay> take() {
        std::vector<RecordedRay> all;
        for (auto& v : log_) {
            all.insert(all.end(), v.begin(), v.end());
            v.clear();
        }
        return all;
    }

  private:
    const EmbreeScene& scene_;
    mutable tbb::enumerable_thread_specific<std::vector<RecordedRay>> log_;
};

}  // namespace glint::bench
