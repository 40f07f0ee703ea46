// SPDX-License-Identifier: Apache-2.0
#include "render/renderer.h"

#include "accel/embree_scene.h"
#include "host/imageio.h"
#include "render/image_memory.h"
#include "render/pixel_filter.h"
#include "render/progress.h"
#include "render/samplers.h"

#include <glint/error.h>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <optional>

namespace glint {

namespace {

struct ThreadState {
    RayStats stats;
    uint64_t nonFinite = 0;
    uint64_t tiles = 0;
};

bool finite(const Colour& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

/// How a pixel's samples are laid out: adaptive sampling takes them in batches of min_spp and
/// may stop after any batch; each batch is an nx x ny grid of strata with one sample each, as
/// square as its divisors allow (a prime batch stratifies along x only). Leaving cells empty
/// would bias the estimate, not merely add noise, which is why a pixel stops only between
/// batches.
struct SampleLayout {
    bool adaptive;
    int batch, spp, nx, ny;
    double target2;
    explicit SampleLayout(const RenderSettings& s)
        : adaptive(s.noiseTarget > 0),
          batch(adaptive ? std::min(s.minSpp, s.spp) : s.spp),
          spp(s.spp - s.spp % batch),
          target2(double(s.noiseTarget) * double(s.noiseTarget)) {
        nx = int(std::sqrt(double(batch)));
        while (batch % nx != 0) --nx;
        nx = batch / nx;
        ny = batch / nx;
    }
};

/// Whether a pixel of adaptive sampling is done before sample i: the squared relative standard
/// error of its mean, relative as relMSE is (tools/compare-peers), channel by channel against
/// mean^2 + 0.01 (so that a black pixel converges), averaged over them.
bool converged(const PixelWelford& w, int i, const SampleLayout& l, int minSpp) {
    if (i == 0 || i % l.batch != 0 || i < minSpp) return false;
    double relVariance = 0;
    for (int c = 0; c < 3; ++c)
        relVariance +=
            w.m2[c] / double(w.taken - 1) / double(w.taken) / (w.mean[c] * w.mean[c] + 0.01);
    return relVariance / 3 <= l.target2;
}

void startJob(const RenderSettings& s, const RenderJob& job, RenderState& st) {
    describeFrame(s, st);
    st.version = job.version;
    st.settings = job.settings;
    st.sceneHash = job.sceneHash;
    st.seed = s.seed;
    st.window = job.crop.value_or(PixelWindow{0, 0, s.width, s.height});
    st.sampleBegin = job.samples ? job.samples->first : 0;
    st.sampleEnd = job.samples ? job.samples->second : st.spp;
    const PixelWindow& w = st.window;
    if (w.x0 < 0 || w.y0 < 0 || w.x1 > s.width || w.y1 > s.height || w.x0 >= w.x1 || w.y0 >= w.y1)
        throwError(FileLoc{"--crop"}, "crop " + std::to_string(w.x0) + "," + std::to_string(w.y0) +
                                          "," + std::to_string(w.x1) + "," + std::to_string(w.y1) +
                                          " is not a non-empty window of the " +
                                          std::to_string(s.width) + "x" + std::to_string(s.height) +
                                          " frame");
    if (st.sampleBegin >= st.sampleEnd || st.sampleEnd > st.spp)
        throwError(FileLoc{"--samples"}, "samples " + std::to_string(st.sampleBegin) + ":" +
                                             std::to_string(st.sampleEnd) +
                                             " is not a non-empty range within the render's " +
                                             std::to_string(st.spp) + " samples per pixel");
    if (st.adaptive && (st.sampleBegin != 0 || st.sampleEnd != st.spp))
        throwError(FileLoc{"--samples"},
                   "a sample range cannot be rendered with adaptive sampling "
                   "(noise_target): where a pixel stops depends on all its samples");
    // Before the first buffer of the image is allocated (the block records below).
    ImageJob memoryJob = imageJobFor(s, job.crop, job.samples, workerCount(s));
    memoryJob.resumed = job.resume != nullptr;
    memoryJob.checkpoint = job.checkpointSeconds > 0 && job.checkpoint;
    checkImageMemory(memoryJob, uint64_t(textureCacheMegabytes(s)) << 20, FileLoc{job.sceneFile});
    // Every block that reaches a pixel of the window, so that its pixels get every splat.
    const int m = st.grid.margin;
    const PixelWindow reach{w.x0 - m, w.y0 - m, w.x1 + m, w.y1 + m};
    st.blocks.assign(size_t(st.grid.count()), BlockRecord{});
    for (int i = 0; i < st.grid.count(); ++i) {
        const BlockGeometry b = st.grid.at(i);
        st.blocks[size_t(i)].inJob =
            reach.intersects({b.x0, b.y0, b.x0 + b.width, b.y0 + b.height});
    }
}

}  // namespace

int workerCount(const RenderSettings& s) {
    return s.threads > 0 ? s.threads : tbb::this_task_arena::max_concurrency();
}

bool RenderState::complete() const {
    return std::all_of(blocks.begin(), blocks.end(),
                       [](const BlockRecord& b) { return !b.inJob || b.complete; });
}

double RenderState::progress() const {
    double all = 0, done = 0;
    const double samples = double(sampleEnd - sampleBegin);
    for (int i = 0; i < grid.count(); ++i) {
        const BlockRecord& r = blocks[size_t(i)];
        if (!r.inJob) continue;
        const BlockGeometry b = grid.at(i);
        const double pixels = double(b.width) * double(b.height);
        all += pixels * samples;
        done += pixels * (r.complete ? samples : double(r.done));
    }
    return all > 0 ? done / all : 1;
}

void describeFrame(const RenderSettings& s, RenderState& st) {
    const PixelFilterWeights filter(s);
    const int margin = filter.margin();
    // A box filter's block is a tile. A wider filter's is at least four margins wide, so that
    // its ring (the block expanded by the margin, less its core) stays within twice its area,
    // and at least 16 pixels, so that the ring is no bigger than the block for the usual
    // Gaussian.
    st.grid = {s.width, s.height, margin == 0 ? s.tileSize : std::max(16, 4 * margin), margin};
    const SampleLayout layout(s);
    st.spp = uint32_t(layout.spp);
    st.adaptive = layout.adaptive;
}

RenderResult renderImage(const Camera& camera, Integrator& integrator, const SceneView& scene,
                         const RenderSettings& s, bool showProgress, const RenderJob& job) {
    // Image textures all read through OpenImageIO's shared cache (plugins/textures/image.cpp),
    // which takes its share of the memory budget; the image buffers must fit in the rest.
    RenderResult result;
    RenderState& st = result.state;
    startJob(s, job, st);
    imageio::boundTextureCache(textureCacheMegabytes(s));
    if (job.resume) {
        const RenderState& r = *job.resume;
        if (r.grid.width != st.grid.width || r.grid.height != st.grid.height ||
            r.grid.block != st.grid.block || r.grid.margin != st.grid.margin || r.spp != st.spp ||
            r.adaptive != st.adaptive || !(r.window == st.window) ||
            r.sampleBegin != st.sampleBegin || r.sampleEnd != st.sampleEnd ||
            r.blocks.size() != st.blocks.size())
            throwError(FileLoc{"--resume"},
                       "the state to resume is of another frame, crop or sample range");
        st.blocks = r.blocks;
    }

    const SampleLayout layout(s);
    const PixelFilterWeights filter(s);
    const int margin = st.grid.margin;
    const int window = 2 * margin + 1;
    const bool wholeRange = st.sampleBegin == 0 && st.sampleEnd == st.spp;
    const bool useSobol = s.sampler == SamplerType::Sobol;
    const uint64_t rngSeed = mixBits(s.seed ^ 0x9e3779b97f4a7c15ull);
    const RayCone cone = camera.pixelCone(s.width, s.height);

    integrator.prepare(scene);
    tbb::enumerable_thread_specific<ThreadState> threadState;
    auto start = std::chrono::steady_clock::now();
    using Clock = std::chrono::steady_clock;
    const bool checkpoints = job.checkpointSeconds > 0 && job.checkpoint;
    auto nextCheckpoint =
        start + std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(checkpoints ? job.checkpointSeconds : 0));
    std::atomic<bool> stopped{false};
    // Workers leave at the next sample when the caller stops the render or a checkpoint is due.
    auto pause = [&] {
        if (stopped.load(std::memory_order_relaxed)) return true;
        if ((job.stopRequested && job.stopRequested()) ||
            (checkpoints && Clock::now() >= nextCheckpoint)) {
            stopped.store(true, std::memory_order_relaxed);
            return true;
        }
        return false;
    };

    // Renders the block's remaining samples, or those until pause() says stop. Sample-major:
    // sample i of every pixel goes into one leaf, so that the tree is over sample indices.
    auto renderBlock = [&](ThreadState& ts, const BlockGeometry& b, BlockRecord& rec) {
        const int ew = b.expandedWidth();
        const size_t splatFloats = b.splatFloats();
        const size_t pixels = size_t(b.width) * size_t(b.height);
        if (layout.adaptive && rec.welford.empty()) rec.welford.assign(pixels, PixelWelford{});
        float wx[2 * 16 + 1], wy[2 * 16 + 1];  // margin <= 16: gaussian_sigma <= 4
        SobolSampler sobol(s.seed, layout.spp);
        for (uint32_t i = st.sampleBegin + rec.done; i < st.sampleEnd; ++i) {
            if (pause()) return;
            std::vector<float> leaf(b.nodeFloats(), 0.f);
            bool active = false;
            for (int y = b.y0; y < b.y0 + b.height; ++y)
                for (int x = b.x0; x < b.x0 + b.width; ++x) {
                    const size_t local = size_t(y - b.y0) * size_t(b.width) + size_t(x - b.x0);
                    PixelWelford* wf = layout.adaptive ? &rec.welford[local] : nullptr;
                    if (wf && !wf->stopped && converged(*wf, int(i), layout, s.minSpp))
                        wf->stopped = 1;
                    if (wf && wf->stopped) continue;
                    active = true;
                    const size_t index = size_t(y) * size_t(s.width) + size_t(x);
                    // A stream per (pixel, sample): a sample never depends on how many numbers
                    // the samples before it drew, so any sample can be the first one rendered.
                    Rng rng(index, mixBits(rngSeed + i));
                    IndependentSampler independent(rng);
                    Sampler& sampler = useSobol ? static_cast<Sampler&>(sobol) : independent;
                    float u = 0.5f, v = 0.5f;  // the sample's place in its pixel
                    if (useSobol) {
                        // The first two dimensions place the sample in the pixel; with one
                        // sample per pixel they are scrambled too, not the pixel centre.
                        sobol.startPixelSample(index, i);
                        Vec2f p = sobol.get2D();
                        u = p.x, v = p.y;
                    } else if (layout.spp > 1) {
                        const int cell = int(i) % layout.batch;  // the sample's stratum
                        const int column = cell % layout.nx, row = cell / layout.nx;
                        u = (float(column) + rng.uniform()) / float(layout.nx);
                        v = (float(row) + rng.uniform()) / float(layout.ny);
                    }
                    Ray ray = camera.generateRay({float(x) + u, float(y) + v}, s.width, s.height);
                    AovSample aov;
                    aov.depth = -1;
                    aov.albedoWanted = s.albedoAov;
                    TraceContext ctx{&scene, &rng, &ts.stats, &aov, &sampler, cone};
                    const bool seen = ray.d.x != 0 || ray.d.y != 0 || ray.d.z != 0;
                    Colour L = seen ? integrator.radiance(ray, ctx) : Colour(0.f);
                    if (!finite(L)) {
                        ++ts.nonFinite;
                        L = Colour(0.f);
                    }
                    if (wf) {
                        ++wf->taken;
                        const float channels[3] = {L.r, L.g, L.b};
                        for (int c = 0; c < 3; ++c) {
                            double delta = double(channels[c]) - wf->mean[c];
                            wf->mean[c] += delta / wf->taken;
                            wf->m2[c] += delta * (double(channels[c]) - wf->mean[c]);
                        }
                    }
                    // Alpha is coverage over a transparent (black) background, as in POV-Ray;
                    // a coloured background is opaque. Colour is then premultiplied either way.
                    const float covered =
                        seen && (aov.depth >= 0 || !scene.background(ray).isBlack()) ? 1.f : 0.f;
                    for (int k = 0; k < window; ++k) {
                        wx[k] = filter.weight1D(float(k - margin) + 0.5f - u);
                        wy[k] = filter.weight1D(float(k - margin) + 0.5f - v);
                    }
                    const int lx = x - b.x0, ly = y - b.y0;  // the window's corner, expanded
                    for (int j = 0; j < window; ++j) {
                        if (wy[j] == 0) continue;
                        float* row = &leaf[kSplat * (size_t(ly + j) * size_t(ew) + size_t(lx))];
                        for (int k = 0; k < window; ++k) {
                            float w = wx[k] * wy[j];
                            float* px = row + kSplat * k;
                            px[0] += L.r * w, px[1] += L.g * w, px[2] += L.b * w;
                            px[3] += covered * w, px[4] += w;
                        }
                    }
                    // The AOVs are the pixel's own samples, by their weight at its centre.
                    const float w = wx[margin] * wy[margin];
                    float* own = &leaf[splatFloats + kOwn * local];
                    own[kOwnWeight] = w;
                    if (aov.depth >= 0) {
                        const float a[3] = {aov.albedo.r, aov.albedo.g, aov.albedo.b};
                        const float n[3] = {aov.normal.x, aov.normal.y, aov.normal.z};
                        for (int c = 0; c < 3; ++c) {
                            own[kOwnAlbedo + c] = a[c] * w;
                            own[kOwnNormal + c] = n[c] * w;
                        }
                        own[kOwnDepth] = aov.depth * w;
                        own[kOwnHitWeight] = w;
                    }
                    own[kOwnCount] = 1;
                }
            // Every pixel converged: the block is done, and the samples it skips add nothing.
            if (!active) break;
            pushLeaf(rec.nodes, i, std::move(leaf));
            ++rec.done;
        }
        rec.complete = true;
        rec.welford.clear();
        if (wholeRange) {
            rec.total = foldNodes(rec.nodes);
            rec.nodes.clear();
        }
    };

    // Tiles, the unit of scheduling, are whole blocks.
    const BlockGrid& grid = st.grid;
    const int tileBlocks = std::max(1, (s.tileSize + grid.block - 1) / grid.block);
    const int tilesX = (grid.blocksX() + tileBlocks - 1) / tileBlocks;
    const int tilesY = (grid.blocksY() + tileBlocks - 1) / tileBlocks;
    auto tileBlocksOf = [&](int tile, auto&& f) {
        const int bx0 = (tile % tilesX) * tileBlocks, by0 = (tile / tilesX) * tileBlocks;
        for (int by = by0; by < std::min(by0 + tileBlocks, grid.blocksY()); ++by)
            for (int bx = bx0; bx < std::min(bx0 + tileBlocks, grid.blocksX()); ++bx)
                f(by * grid.blocksX() + bx);
    };
    auto pendingTiles = [&] {
        std::vector<int> tiles;
        for (int t = 0; t < tilesX * tilesY; ++t) {
            bool pending = false;
            tileBlocksOf(t, [&](int bi) {
                const BlockRecord& r = st.blocks[size_t(bi)];
                pending = pending || (r.inJob && !r.complete);
            });
            if (pending) tiles.push_back(t);
        }
        return tiles;
    };
    std::vector<int> tiles = pendingTiles();
    Progress progress(int(tiles.size()), showProgress);
    auto renderTile = [&](int tile) {
        EmbreeFloatModeScope floatMode;
        ThreadState& ts = threadState.local();
        bool whole = true;
        tileBlocksOf(tile, [&](int bi) {
            BlockRecord& r = st.blocks[size_t(bi)];
            if (r.inJob && !r.complete) renderBlock(ts, grid.at(bi), r);
            whole = whole && (!r.inJob || r.complete);
        });
        ++ts.tiles;
        if (whole) progress.advance();
    };
    auto run = [&] {
        // Grain 1: tiles are the unit of load balancing and already amortise scheduling.
        tbb::parallel_for(tbb::blocked_range<size_t>(0, tiles.size(), 1),
                          [&](const tbb::blocked_range<size_t>& r) {
                              for (size_t t = r.begin(); t != r.end(); ++t) renderTile(tiles[t]);
                          });
    };
    std::optional<tbb::task_arena> arena;
    if (s.threads > 0) arena.emplace(s.threads);
    while (!tiles.empty()) {
        if (arena)
            arena->execute(run);
        else
            run();
        tiles = pendingTiles();
        if (tiles.empty() || !checkpoints || (job.stopRequested && job.stopRequested())) break;
        // A checkpoint was due: the workers have left their blocks between two samples.
        job.checkpoint(st);
        nextCheckpoint = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(job.checkpointSeconds));
        stopped.store(false);
    }
    progress.finish();
    result.image = assembleImage(st.grid, st.blocks, st.window);
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    for (const ThreadState& ts : threadState) {
        result.stats.merge(ts.stats);
        result.nonFiniteSamples += ts.nonFinite;
        if (ts.tiles > 0) ++result.tileThreads;
    }
    return result;
}

}  // namespace glint
