// SPDX-License-Identifier: Apache-2.0
// The render loop: blocks scheduled on TBB, per-pixel deterministic sampling, stoppable and
// resumable between any two samples of a block (render/film_blocks.h).
#pragma once

#include "render/film_blocks.h"
#include "scene/scene.h"

#include <glint/integrator.h>
#include <glint/output.h>

#include <functional>
#include <optional>
#include <string>

namespace glint {

/// Everything a render has done, in the form checkpoints and parts store (render/checkpoint.h).
struct RenderState {
    /// Identity: a state resumes or merges only with one of the same.
    std::string version;  // Glint's version
    uint64_t sceneHash = 0;
    std::string settings;  // "key=value" lines of every setting the pixels depend on
    uint64_t seed = 0;
    BlockGrid grid;
    uint32_t spp = 0;  // samples per pixel of the whole render (a whole number of batches)
    bool adaptive = false;
    /// The job: the pixels it is for and its samples [sampleBegin, sampleEnd).
    PixelWindow window;
    uint32_t sampleBegin = 0, sampleEnd = 0;
    std::vector<BlockRecord> blocks;  // one per block of the grid

    bool complete() const;
    /// Samples rendered of all the job's pixel samples, in [0, 1].
    double progress() const;
};

/// What to render of a frame and when to stop. The defaults render the whole frame at once.
struct RenderJob {
    std::optional<PixelWindow> crop;
    /// Sample indices [begin, end) of every pixel; nullopt: all of them.
    std::optional<std::pair<uint32_t, uint32_t>> samples;
    /// A state to continue (its identity is the caller's to check, its geometry renderImage's).
    const RenderState* resume = nullptr;
    /// Identity stamped on the state.
    std::string version, settings;
    /// Where a refusal of the image buffers (render/image_memory.h) points: the scene file.
    std::string sceneFile = "render";
    uint64_t sceneHash = 0;
    /// Polled by every worker between two samples of a block: true stops the render, which
    /// returns what it has. Must be thread-safe.
    std::function<bool()> stopRequested;
    /// Called every `checkpointSeconds` (0: never) with the state, while the workers wait.
    double checkpointSeconds = 0;
    std::function<void(const RenderState&)> checkpoint;
};

struct RenderResult {
    Image image;  // the job's window
    RayStats stats;
    double seconds = 0;
    /// Samples whose radiance was NaN or infinite and were dropped (counted, never written).
    uint64_t nonFiniteSamples = 0;
    /// How many distinct threads rendered at least one tile. Tests of thread-count independence
    /// need it: a second worker that never joined makes a "two-thread" render a one-thread one.
    int tileThreads = 0;
    RenderState state;
    bool complete() const { return state.complete(); }
};

/// The block grid, the samples per pixel and the adaptive flag that `s` gives (every state
/// rendered with `s` has them).
void describeFrame(const RenderSettings& s, RenderState& state);

/// The workers a render with `s` runs on: its threads, else the calling arena's.
int workerCount(const RenderSettings& s);

/// Renders `camera` through `integrator` on `scene`. Each pixel's samples are drawn from a
/// random sequence determined by (seed, pixel, sample) alone and summed in a fixed tree, so the
/// image is bit-identical for any number of threads, any interruptions and any split of the
/// frame into crops and sample ranges. Throws glint::Error when the job does not fit the frame,
/// the state to resume does not fit the job, or the image buffers do not fit the memory budget
/// (checked before they are allocated).
RenderResult renderImage(const Camera& camera, Integrator& integrator, const SceneView& scene,
                         const RenderSettings& settings, bool showProgress,
                         const RenderJob& job = {});

}  // namespace glint
