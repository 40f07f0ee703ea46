// SPDX-License-Identifier: Apache-2.0
// What a render's image buffers will take, estimated from the resolution, the channels and the
// layers before any of them is allocated, and held to the memory budget (glint/memory.h,
// --max-memory), so that a frame too large for the machine is one clear error rather than an
// exhausted machine or a std::bad_alloc hours into a render.
#pragma once

#include "render/film_blocks.h"
#include "scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace glint {

/// The frame, the job and the machine an estimate is for.
struct ImageJob {
    int width = 0, height = 0;  // the frame
    PixelWindow window;         // the pixels rendered and written (a crop, or the frame)
    BlockGrid grid;             // describeFrame()'s
    uint32_t spp = 0, sampleBegin = 0, sampleEnd = 0;
    bool adaptive = false;
    int threads = 1;          // workers that hold a block in flight at once
    bool resumed = false;     // a state read back is held beside the one rendered
    bool checkpoint = false;  // the state is encoded for a file at the end
};

/// Bytes of each of a render's image buffers, and the most held at once.
struct ImageMemory {
    uint64_t blocks = 0;    // one record per block of the frame
    uint64_t state = 0;     // the job's blocks' sums: totals, or sample-tree nodes of a range
    uint64_t inFlight = 0;  // per worker: the leaf, the nodes and the statistics of its block
    uint64_t film = 0;      // assembly: the frame's splat and AOV sums
    uint64_t image = 0;     // the window's image: RGBA, albedo, normal, depth, spp
    uint64_t output = 0;    // the largest conversion for a file: an EXR of every channel, the
                            // partial image, or the encoded checkpoint
    uint64_t blockCount = 0;
    /// The most held at once: while rendering, while assembling, while writing.
    uint64_t peak() const;
};

ImageMemory estimateImageMemory(const ImageJob& job);

/// The job `s` gives with an optional crop and sample range (as renderImage runs it).
ImageJob imageJobFor(const RenderSettings& s, const std::optional<PixelWindow>& crop,
                     const std::optional<std::pair<uint32_t, uint32_t>>& samples, int threads);

/// OpenImageIO's texture cache bound for a render: the scene's texture_cache_mb, but at most a
/// quarter of the budget (at least 1 MiB), so that textures and image buffers share it.
int textureCacheMegabytes(const RenderSettings& s);

/// Throws glint::Error at `loc` when the job's image buffers, with the texture cache's share
/// (`textureBytes`), need more than the budget: the message names the resolution, the bytes,
/// the limit and how to raise it. Also refuses a frame of more blocks than an int counts.
void checkImageMemory(const ImageJob& job, uint64_t textureBytes, const FileLoc& loc);

}  // namespace glint
