// SPDX-License-Identifier: Apache-2.0
#include "render/renderer.h"

#include "accel/embree_scene.h"
#include "render/progress.h"
#include "render/samplers.h"

#include <OpenImageIO/imagecache.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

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

}  // namespace

RenderResult renderImage(const Camera& camera, Integrator& integrator, const SceneView& scene,
                         const RenderSettings& s, bool showProgress) {
    // Image textures all read through OpenImageIO's shared cache (plugins/textures/image.cpp).
    OIIO::ImageCache::create(/*shared=*/true)->attribute("max_memory_MB", float(s.textureCacheMb));
    RenderResult result;
    Image& img = result.image;
    img.width = s.width;
    img.height = s.height;
    size_t pixels = size_t(s.width) * size_t(s.height);
    img.rgba.assign(4 * pixels, 0.f);
    img.albedo.assign(3 * pixels, 0.f);
    img.normal.assign(3 * pixels, 0.f);
    img.depth.assign(pixels, 0.f);

    const int tilesX = (s.width + s.tileSize - 1) / s.tileSize;
    const int tilesY = (s.height + s.tileSize - 1) / s.tileSize;
    const int spp = s.spp;
    // Strata: an nx x ny grid with exactly spp cells, one sample each, as square as spp's
    // divisors allow (a prime spp stratifies along x only). Leaving cells empty would bias the
    // estimate, not merely add noise.
    int nx = int(std::sqrt(double(spp)));
    while (spp % nx != 0) --nx;
    nx = spp / nx;
    const int ny = spp / nx;
    const bool gaussian = s.filter == PixelFilter::Gaussian;
    const float radius = gaussian ? 3 * s.gaussianSigma : 0.5f;
    const float invTwoSigma2 = 1.f / (2 * s.gaussianSigma * s.gaussianSigma);

    integrator.prepare(scene);
    tbb::enumerable_thread_specific<ThreadState> threadState;
    Progress progress(tilesX * tilesY, showProgress);
    auto start = std::chrono::steady_clock::now();

    const RayCone cone = camera.pixelCone(s.width, s.height);
    auto renderTile = [&](int tile) {
        configureThreadForEmbree();
        ThreadState& ts = threadState.local();
        int x0 = (tile % tilesX) * s.tileSize, y0 = (tile / tilesX) * s.tileSize;
        int x1 = std::min(x0 + s.tileSize, s.width), y1 = std::min(y0 + s.tileSize, s.height);
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                size_t index = size_t(y) * size_t(s.width) + size_t(x);
                Rng rng(index, mixBits(s.seed ^ 0x9e3779b97f4a7c15ull));
                IndependentSampler independent(rng);
                SobolSampler sobol(s.seed, spp);
                const bool useSobol = s.sampler == SamplerType::Sobol;
                Sampler& sampler = useSobol ? static_cast<Sampler&>(sobol) : independent;
                Colour sum;
                float weightSum = 0, alpha = 0, depthSum = 0, depthWeight = 0;
                Colour albedo;
                Vec3f normal;
                for (int i = 0; i < spp; ++i) {
                    float dx = 0, dy = 0;  // offset from the pixel centre in pixels
                    if (useSobol) {
                        // The first two dimensions place the sample in the pixel; with one
                        // sample per pixel they are scrambled too, not the pixel centre.
                        sobol.startPixelSample(index, uint32_t(i));
                        Vec2f u = sobol.get2D();
                        dx = (2 * u.x - 1) * radius;
                        dy = (2 * u.y - 1) * radius;
                    } else if (spp > 1) {
                        int column = i % nx, row = i / nx;  // the sample's stratum
                        float u = (float(column) + rng.uniform()) / float(nx);
                        float v = (float(row) + rng.uniform()) / float(ny);
                        dx = (2 * u - 1) * radius;
                        dy = (2 * v - 1) * radius;
                    }
                    float w = gaussian ? std::exp(-(dx * dx + dy * dy) * invTwoSigma2) : 1.f;
                    Ray ray = camera.generateRay({float(x) + 0.5f + dx, float(y) + 0.5f + dy},
                                                 s.width, s.height);
                    AovSample aov;
                    aov.depth = -1;
                    TraceContext ctx{&scene, &rng, &ts.stats, &aov, &sampler, cone};
                    Colour L = integrator.radiance(ray, ctx);
                    if (!finite(L)) {
                        ++ts.nonFinite;
                        L = Colour(0.f);
                    }
                    sum += L * w;
                    weightSum += w;
                    // Alpha is coverage over a transparent (black) background, as in POV-Ray;
                    // a coloured background is opaque. Colour is then premultiplied either way.
                    if (aov.depth >= 0 || !scene.background(ray).isBlack()) alpha += w;
                    if (aov.depth >= 0) {
                        albedo += aov.albedo * w;
                        normal += aov.normal * w;
                        depthSum += aov.depth * w;
                        depthWeight += w;
                    }
                }
                float inv = weightSum > 0 ? 1 / weightSum : 0;
                float* px = &img.rgba[4 * index];
                px[0] = sum.r * inv;
                px[1] = sum.g * inv;
                px[2] = sum.b * inv;
                px[3] = alpha * inv;
                float* a = &img.albedo[3 * index];
                a[0] = albedo.r * inv, a[1] = albedo.g * inv, a[2] = albedo.b * inv;
                float nl = length(normal);
                if (nl > 0) normal = normal / nl;
                float* n = &img.normal[3 * index];
                n[0] = normal.x, n[1] = normal.y, n[2] = normal.z;
                img.depth[index] = depthWeight > 0 ? depthSum / depthWeight
                                                   : std::numeric_limits<float>::infinity();
            }
        ++ts.tiles;
        progress.advance();
    };

    auto run = [&] {
        // Grain 1: tiles are the unit of load balancing and already amortise scheduling.
        tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1),
                          [&](const tbb::blocked_range<int>& r) {
                              for (int t = r.begin(); t != r.end(); ++t) renderTile(t);
                          });
    };
    if (s.threads > 0) {
        tbb::task_arena arena(s.threads);
        arena.execute(run);
    } else {
        run();
    }
    progress.finish();
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const ThreadState& ts : threadState) {
        result.stats.merge(ts.stats);
        result.nonFiniteSamples += ts.nonFinite;
        if (ts.tiles > 0) ++result.tileThreads;
    }
    return result;
}

}  // namespace glint
