// SPDX-License-Identifier: Apache-2.0
// The Embree layer: the only code in Glint that calls Embree. It owns the device (with an error
// callback), builds one scene from the scene records -- native triangles, instances for meshes
// placed more than once, and user geometry that adapts analytic shape plugins -- and answers
// the SceneView queries integrators make.
#pragma once

#include "scene/scene.h"

#include <glint/scene.h>

#include <embree3/rtcore.h>

#include <memory>
#include <string>
#include <vector>

namespace glint {

class EmbreeScene final : public SceneView {
  public:
    struct Options {
        /// RTC_SCENE_FLAG_ROBUST: fewer false misses at edges, at some traversal cost.
        bool robust = false;
    };

    /// Builds the acceleration structure. Throws glint::Error (at the shape's file:line) when
    /// Embree rejects the input.
    explicit EmbreeScene(const SceneDescription& scene, Options options);
    explicit EmbreeScene(const SceneDescription& scene) : EmbreeScene(scene, Options{}) {}
    ~EmbreeScene() override;
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    bool intersect(const Ray& ray, float tMax, SurfaceHit* hit) const override;
    Colour transmittance(const Ray& ray, float tMax) const override;
    std::span<const Light* const> lights() const override { return lights_; }
    Colour background(const Ray&) const override { return background_; }
    Colour ambientLight() const override { return ambientLight_; }

    double buildSeconds() const { return buildSeconds_; }
    /// Meshes built once and instanced, and the Embree instances placing them.
    int sharedMeshes() const { return sharedMeshes_; }
    int instances() const { return instances_; }
    /// Bytes Embree allocated for the scene (its memory monitor), after the build.
    int64_t acceleratorBytes() const { return acceleratorBytes_; }

    /// Bare Embree queries on the same scene, without hit resolution or shading: the baseline
    /// the benchmarks compare integrators against.
    bool rawIntersect(const Ray& ray, float tMax) const;
    bool rawOccluded(const Ray& ray, float tMax) const;

    struct Impl;

  private:
    std::unique_ptr<Impl> impl_;
    std::vector<const Light*> lights_;
    Colour background_, ambientLight_;
    double buildSeconds_ = 0;
    int sharedMeshes_ = 0, instances_ = 0;
    int64_t acceleratorBytes_ = 0;
};

/// Sets flush-to-zero and denormals-are-zero on the calling thread, as Embree requires for speed.
void configureThreadForEmbree();

}  // namespace glint
