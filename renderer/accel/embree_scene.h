// SPDX-License-Identifier: Apache-2.0
// The Embree layer: the only code in Glint that calls Embree. EmbreeScene builds one scene from
// the scene records (scene_build.h) and answers the SceneView queries integrators make; the
// device, the hit-error numerics, the user-geometry adapter and the transmission filter are in
// the files beside this one.
#pragma once

#include "accel/device.h"
#include "accel/subdivision_choice.h"
#include "scene/scene.h"

#include <glint/scene.h>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace glint {

namespace accel {
struct BuiltScene;
}

class EmbreeScene final : public SceneView {
  public:
    struct Options {
        /// RTC_SCENE_FLAG_ROBUST: fewer false misses at edges, at some traversal cost.
        bool robust = false;
    };

    /// Builds the acceleration structure. Throws glint::Error (at the shape's file:line) when
    /// Embree rejects the input.
    explicit EmbreeScene(const SceneDescription& desc, Options options);
    explicit EmbreeScene(const SceneDescription& scene) : EmbreeScene(scene, Options{}) {}
    ~EmbreeScene() override;
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    bool intersect(const Ray& ray, float tMax, SurfaceHit* hit) const override;
    Colour transmittance(const Ray& ray, float tMax) const override;
    Colour transmittanceTo(const Ray& ray, float tMax, const Light* light,
                           uint32_t primitive) const override;
    std::span<const Light* const> lights() const override { return lights_; }
    std::span<const Material* const> materials() const override { return materials_; }
    Bounds3f bounds() const override { return bounds_; }
    Colour background(const Ray&) const override { return background_; }
    Colour ambientLight() const override { return ambientLight_; }

    double buildSeconds() const { return buildSeconds_; }
    /// Meshes built once and instanced, and the Embree instances placing them.
    int sharedMeshes() const;
    int instances() const;
    /// Bytes Embree allocated for the scene (its memory monitor), after the build.
    int64_t acceleratorBytes() const { return acceleratorBytes_; }
    /// The way and rates of each subdiv shape whose "auto" method the build chose, in scene
    /// order.
    std::span<const accel::SubdivisionChoice> subdivisionChoices() const;

    /// Bare Embree queries on the same scene, without hit resolution or shading: the baseline
    /// the benchmarks compare integrators against.
    bool rawIntersect(const Ray& ray, float tMax) const;
    bool rawOccluded(const Ray& ray, float tMax) const;

  private:
    std::unique_ptr<accel::BuiltScene> built_;
    std::vector<const Light*> lights_;
    std::vector<const Material*> materials_;
    Colour background_, ambientLight_;
    Bounds3f bounds_;
    double buildSeconds_ = 0;
    int64_t acceleratorBytes_ = 0;
};

}  // namespace glint
