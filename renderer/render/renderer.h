// SPDX-License-Identifier: Apache-2.0
// The render loop: tiles scheduled on TBB, per-pixel deterministic sampling.
#pragma once

#include "scene/scene.h"

#include <glint/integrator.h>
#include <glint/output.h>

namespace glint {

struct RenderResult {
    Image image;
    RayStats stats;
    double seconds = 0;
    /// Samples whose radiance was NaN or infinite and were dropped (counted, never written).
    uint64_t nonFiniteSamples = 0;
    /// How many distinct threads rendered at least one tile. Tests of thread-count independence
    /// need it: a second worker that never joined makes a "two-thread" render a one-thread one.
    int tileThreads = 0;
};

/// Renders `camera` through `integrator` on `scene`. Each pixel's samples are drawn from a
/// random sequence determined by (seed, pixel) alone and summed in a fixed order, so the image is
/// bit-identical for any number of threads.
RenderResult renderImage(const Camera& camera, Integrator& integrator, const SceneView& scene,
                         const RenderSettings& settings, bool showProgress);

}  // namespace glint
