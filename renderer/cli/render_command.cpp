// SPDX-License-Identifier: Apache-2.0
// glint render: load, build, render (stoppable, checkpointed, resumable, cropped, a sample
// range), write.
#include "accel/embree_scene.h"
#include "cli/args.h"
#include "cli/signals.h"
#include "cli/state_image.h"
#include "host/plugin_host.h"
#include "render/checkpoint.h"
#include "render/image_memory.h"
#include "render/renderer.h"
#include "render/stats.h"

#include <glint/error.h>

#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

namespace glint::cli {

namespace {

const char* filterName(PixelFilter f) {
    return f == PixelFilter::Gaussian ? "gaussian" : "box";
}

/// Every setting the pixels depend on, one "key=value" per line: a checkpoint or part resumes
/// and merges only with a render of the same. Threads and the tile size are not among them (the
/// image does not depend on them); the block size the tile size gives a box filter is.
std::string settingsText(const SceneDescription& scene, const SceneOverrides& o,
                         const RenderState& frame) {
    const RenderSettings& s = scene.render;
    std::ostringstream t;
    t.precision(9);
    t << "resolution=" << s.width << "x" << s.height << "\n"
      << "spp=" << s.spp << "\n"
      << "seed=" << s.seed << "\n"
      << "integrator=" << scene.integratorType << "\n"
      << "filter=" << filterName(s.filter) << "\n"
      << "gaussian_sigma=" << s.gaussianSigma << "\n"
      << "sampler=" << (s.sampler == SamplerType::Sobol ? "sobol" : "independent") << "\n"
      << "noise_target=" << s.noiseTarget << "\n"
      << "min_spp=" << s.minSpp << "\n"
      << "block=" << frame.grid.block << "\n"
      << "render_space=" << (s.renderSpace == RenderSpace::World ? "world" : "camera") << "\n"
      << "albedo=" << s.albedoAov << "\n"
      << "camera=" << o.camera.value_or("") << "\n"
      << "allow_external_files=" << o.allowExternalFiles << "\n"
      << "one_sided_emission=" << o.oneSidedEmission << "\n"
      << "default_environment=" << o.defaultEnvironment << "\n"
      << "strict=" << o.strict << "\n";
    for (const std::string& p : o.includePaths) t << "include_path=" << p << "\n";
    return t.str();
}

uint64_t sceneContentHash(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in ? std::streamoff(in.tellg()) : 0;
    std::string bytes(size_t(std::max<std::streamoff>(size, 0)), '\0');
    in.seekg(0);
    in.read(bytes.data(), std::streamsize(bytes.size()));
    return fnv1a(bytes);
}

std::string windowText(const PixelWindow& w) {
    return std::to_string(w.x0) + "," + std::to_string(w.y0) + "," + std::to_string(w.x1) + "," +
           std::to_string(w.y1);
}

Attributes stateAttributes(const RenderState& st, const std::string& scenePath,
                           const std::string& status) {
    std::ostringstream progress;
    progress.precision(4);
    int complete = 0, blocks = 0;
    for (const BlockRecord& r : st.blocks) {
        blocks += r.inJob;
        complete += r.inJob && r.complete;
    }
    progress << st.progress() * 100 << "% of the samples; " << complete << " of " << blocks
             << " blocks complete";
    return {{"Software", "Glint " + st.version},
            {"glint:status", status},
            {"glint:scene", scenePath},
            {"glint:progress", progress.str()},
            {"glint:crop", windowText(st.window)},
            {"glint:samples", std::to_string(st.sampleBegin) + ":" + std::to_string(st.sampleEnd)},
            {"glint:settings", st.settings}};
}

}  // namespace

int cmdRender(const Args& a) {
    using Clock = std::chrono::steady_clock;
    installStopSignals();
    if (a.positional.size() != 1) throw UsageError{"render needs exactly one SCENE file"};
    const std::string& scenePath = a.positional[0];
    const std::string checkpointPath = a.checkpoint.empty() ? a.resume : a.checkpoint;
    if (a.checkpointEvery && checkpointPath.empty())
        throw UsageError{"--checkpoint-every needs --checkpoint FILE"};

    PluginHost host;
    host.discover(a.pluginPaths);
    if (!host.refused().empty())
        std::fprintf(stderr, "glint: warning: %zu plugin(s) refused; 'glint plugins' lists why\n",
                     host.refused().size());

    auto t0 = Clock::now();
    SceneDescription scene = loadScene(scenePath, host, a.overrides);
    double parseSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    for (const std::string& w : scene.warnings) std::fprintf(stderr, "%s\n", w.c_str());

    std::string output = a.output.empty() ? scene.outputFile : a.output;
    if (output.empty() && checkpointPath.empty())
        throw UsageError{
            "no output file: give -o OUT, \"output\" in the scene's \"render\" or --checkpoint"};
    // Fail before the render, not after it, when an output cannot be written.
    if (!output.empty()) scene.output->checkPath(output);
    scene.render.albedoAov = scene.output->writesAlbedo();
    if (!a.stats.empty()) checkStatisticsPath(a.stats);
    // The image buffers, before the scene's BVH is built and any of them is allocated (a resumed
    // job's crop is known once its state is read; renderImage checks it then).
    if (a.resume.empty()) {
        ImageJob memoryJob =
            imageJobFor(scene.render, a.crop, a.samples, workerCount(scene.render));
        memoryJob.checkpoint = !checkpointPath.empty();
        checkImageMemory(memoryJob, uint64_t(textureCacheMegabytes(scene.render)) << 20,
                         FileLoc{scenePath});
    }

    RenderJob job;
    RenderState identity;
    describeFrame(scene.render, identity);
    identity.version = job.version = GLINT_VERSION_STRING;
    identity.sceneHash = job.sceneHash = sceneContentHash(scenePath);
    identity.settings = job.settings = settingsText(scene, a.overrides, identity);
    job.crop = a.crop;
    job.samples = a.samples;
    job.sceneFile = scenePath;
    std::optional<RenderState> resumed;
    if (!a.resume.empty()) {
        resumed = readState(a.resume);
        const std::string why = identityMismatch(identity, *resumed);
        if (!why.empty()) throwError(FileLoc{a.resume}, "cannot resume this render: " + why);
        // A resumed job is the one that was started; --crop and --samples may restate it.
        if (a.crop && !(*a.crop == resumed->window))
            throwError(FileLoc{a.resume}, "cannot resume: it is of crop " +
                                              windowText(resumed->window) + ", not " +
                                              windowText(*a.crop));
        const std::pair<uint32_t, uint32_t> range{resumed->sampleBegin, resumed->sampleEnd};
        if (a.samples && *a.samples != range)
            throwError(FileLoc{a.resume}, "cannot resume: it is of samples " +
                                              std::to_string(range.first) + ":" +
                                              std::to_string(range.second));
        job.crop = resumed->window;
        job.samples = range;
        job.resume = &*resumed;
    }
    // Set when the render starts: --time-limit counts rendering, not loading and building.
    std::optional<Clock::time_point> deadline;
    job.stopRequested = [&] {
        return stopSignal() != 0 || (deadline && Clock::now() >= *deadline);
    };
    if (a.checkpointEvery) {
        job.checkpointSeconds = *a.checkpointEvery;
        job.checkpoint = [&](const RenderState& st) {
            // A checkpoint that cannot be written loses nothing yet: the render goes on.
            try {
                writeCheckpoint(st, checkpointPath);
            } catch (const Error& e) {
                std::fprintf(stderr, "glint: warning: checkpoint not written: %s\n", e.what());
            }
        };
    }

    // --threads bounds the BVH build too: Embree builds with TBB inside the calling arena.
    std::optional<tbb::task_arena> arena;
    if (scene.render.threads > 0) arena.emplace(scene.render.threads);
    const double cpuBefore = processCpuSeconds();
    std::unique_ptr<EmbreeScene> accelPtr;
    auto build = [&] { accelPtr = std::make_unique<EmbreeScene>(scene); };
    if (arena)
        arena->execute(build);
    else
        build();
    EmbreeScene& accel = *accelPtr;
    if (!a.quiet)
        for (const accel::SubdivisionChoice& c : accel.subdivisionChoices())
            std::fprintf(stderr, "glint: %s\n", accel::describe(c).c_str());
    if (a.timeLimit)
        deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(*a.timeLimit));
    RenderResult result =
        renderImage(*scene.camera, *scene.integrator, accel, scene.render, !a.quiet, job);
    const double renderCpuSeconds = processCpuSeconds() - cpuBefore;

    if (!result.complete()) {
        const int signal = stopSignal();
        const std::string why = signal == SIGINT    ? "interrupted by SIGINT"
                                : signal == SIGTERM ? "interrupted by SIGTERM"
                                                    : "stopped at the time limit";
        const std::string partial = partialImagePath(output.empty() ? checkpointPath : output);
        if (!checkpointPath.empty()) writeCheckpoint(result.state, checkpointPath);
        writeStateImage(result.image, stateAttributes(result.state, scenePath, why), partial);
        std::fprintf(stderr, "glint: %s after %.1f%% of the samples; wrote %s%s%s\n", why.c_str(),
                     result.state.progress() * 100, partial.c_str(),
                     checkpointPath.empty() ? "" : " and the checkpoint ", checkpointPath.c_str());
        if (!checkpointPath.empty())
            std::fprintf(stderr, "glint: continue with: glint render %s --resume %s\n",
                         scenePath.c_str(), checkpointPath.c_str());
        return kExitStopped;
    }

    if (!output.empty()) {
        RenderMetadata meta;
        meta.software = std::string("Glint ") + GLINT_VERSION_STRING;
        meta.sceneFile = scenePath;
        meta.integrator = scene.integratorType;
        meta.spp = scene.render.spp;
        meta.seed = scene.render.seed;
        meta.renderSeconds = result.seconds;
        scene.output->write(result.image, meta, output);
    }
    // The finished state: the part `glint merge` takes from a crop or sample-range render.
    if (!checkpointPath.empty()) writeCheckpoint(result.state, checkpointPath);
    if (result.nonFiniteSamples > 0)
        std::fprintf(stderr, "glint: warning: %llu samples were NaN or infinite and were dropped\n",
                     static_cast<unsigned long long>(result.nonFiniteSamples));

    if (!a.stats.empty()) {
        RunStatistics st;
        st.scene = scenePath;
        st.integrator = scene.integratorType;
        st.parseSeconds = parseSeconds;
        st.buildSeconds = accel.buildSeconds();
        st.renderSeconds = result.seconds;
        st.renderCpuSeconds = renderCpuSeconds;
        st.rays = result.stats;
        st.acceleratorBytes = accel.acceleratorBytes();
        st.threads = scene.render.threads > 0 ? scene.render.threads
                                              : int(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
        st.spp = scene.render.spp;
        st.width = scene.render.width;
        st.height = scene.render.height;
        st.seed = scene.render.seed;
        st.nonFiniteSamples = result.nonFiniteSamples;
        st.shapeCounters = collectShapeCounters(scene);
        writeStatistics(st, a.stats);
    }
    if (!a.quiet)
        std::fprintf(stderr, "glint: wrote %s (%dx%d, %d spp, %.2fs render, %.3g Mrays/s)\n",
                     (output.empty() ? checkpointPath : output).c_str(), result.image.width,
                     result.image.height, scene.render.spp, result.seconds,
                     result.seconds > 0 ? result.stats.total() / result.seconds / 1e6 : 0.0);
    return 0;
}

}  // namespace glint::cli
