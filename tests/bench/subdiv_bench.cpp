// SPDX-License-Identifier: Apache-2.0
// glint_bench_subdiv: every way of rendering the subdiv shape against its exact limit surface
// (the data of tools/chart-subdiv). Four cages (a creased cube, a smooth cage with extraordinary
// vertices, an open prism with a hole and boundaries, a dome of triangles), each near the camera
// and far from it (the way "auto" took follows its setting);
// for each method and rate: the camera rays' time through EmbreeScene::intersect (best of
// interleaved rounds), the scene's build time and Embree's memory, and against the "limit"
// method's hits on the same rays, the per-pixel position error (the distance along the limit
// normal over the pixel's width there), the shading normal's error in degrees, and the
// silhouette mismatch (rays that one hits and the other misses, or that meet surfaces facing
// more than 30 degrees apart, across a silhouette or a crease, over the rays either hits).
//
//   glint_bench_subdiv [--smoke] [--repeats N] [--resolution WxH] --csv FILE
#include "accel/embree_scene.h"
#include "host/plugin_host.h"
#include "scene/scene.h"
#include "subdiv_cages.h"

#include <glint/glint.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Cage {
    const char* name;
    std::string json;  // the shape's cage keys
};

using glint::test::domeCage;

const Cage kCages[] = {
    {"creased cube",
     R"("positions": [[-1,-1,-1],[1,-1,-1],[1,1,-1],[-1,1,-1],[-1,-1,1],[1,-1,1],[1,1,1],[-1,1,1]],
        "indices": [0,3,2,1, 4,5,6,7, 0,1,5,4, 3,7,6,2, 0,4,7,3, 1,2,6,5],
        "creases": [4,5, 5,6, 6,7, 7,4, 0,4, 1,5, 2,6, 3,7],
        "crease_sharpness": [10, 10, 10, 10, 2, 2, 2, 2])"},
    // A pentagonal prism, pinched and leaning: valence-3 corners, valence-5 cap centres.
    {"smooth pentagonal blob", glint::test::kPentagonalPrism},
    // scenes/subdiv.json's open prism: two triangles and three quads, the top a hole.
    {"open prism",
     R"("positions": [[1,-1,0],[-0.5,-1,0.866],[-0.5,-1,-0.866],[1,1,0],[-0.5,1,0.866],[-0.5,1,-0.866]],
        "face_sizes": [3, 3, 4, 4, 4], "indices": [0,1,2, 3,5,4, 0,3,4,1, 1,4,5,2, 2,5,3,0],
        "holes": [1], "boundary": "edge_and_corner")"},
    {"triangle dome", domeCage()},
};

struct Contender {
    std::string method, setting;  // e.g. "embree", "rate 8"
    std::string json;             // the method's keys
    std::unique_ptr<glint::SceneDescription> desc;
    std::unique_ptr<glint::EmbreeScene> accel;
    std::vector<glint::SurfaceHit> hits;
    std::vector<char> hit;
    double best = 1e30, build = 0;
};

const float kSameSurface = std::cos(30.f * 3.14159265f / 180.f);

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
    bool smoke = false;
    int repeats = 3, width = 160, height = 120;
    std::string csvPath;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--smoke")) {
            smoke = true;
        } else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) {
            repeats = std::atoi(argv[++i]);
        } else if (!std::strcmp(argv[i], "--resolution") && i + 1 < argc &&
                   std::sscanf(argv[++i], "%dx%d", &width, &height) == 2) {
        } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
            csvPath = argv[++i];
        } else {
            std::fprintf(stderr,
                         "usage: glint_bench_subdiv [--smoke] [--repeats N] [--resolution WxH] "
                         "--csv FILE\n");
            return 2;
        }
    }
    if (csvPath.empty() || repeats < 1 || width < 1 || height < 1) {
        std::fprintf(stderr, "glint_bench_subdiv: needs --csv FILE (and positive sizes)\n");
        return 2;
    }
    if (smoke) width = 48, height = 36, repeats = 1;
    FILE* csv = std::fopen(csvPath.c_str(), "w");
    if (!csv) {
        std::fprintf(stderr, "glint_bench_subdiv: cannot write %s\n", csvPath.c_str());
        return 1;
    }
    std::fprintf(csv,
                 "cage,distance,method,setting,rays,render_seconds,build_seconds,"
                 "accelerator_bytes,mean_pixel_error,max_pixel_error,mean_normal_degrees,"
                 "max_normal_degrees,silhouette_mismatch\n");

    std::vector<std::pair<std::string, std::string>> methods = {{"limit", R"("method": "limit")"}};
    const std::vector<int> rates =
        smoke ? std::vector<int>{2, 8} : std::vector<int>{2, 4, 8, 16, 32};
    const std::vector<int> levels =
        smoke ? std::vector<int>{1, 3} : std::vector<int>{1, 2, 3, 4, 5};
    for (int r : rates)
        methods.push_back({"embree", "\"method\": \"embree\", \"rate\": " + std::to_string(r)});
    for (int l : levels)
        methods.push_back({"osd", "\"method\": \"osd\", \"level\": " + std::to_string(l)});
    for (int l : levels)
        methods.push_back({"osd adaptive",
                           "\"method\": \"osd\", \"refinement\": \"adaptive\", "
                           "\"patch_segments\": 4, \"level\": " +
                               std::to_string(l)});
    methods.push_back({"auto", R"("method": "auto")"});

    glint::PluginHost host;
    host.discover({GLINT_BENCH_PLUGIN_DIR});
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("glint-bench-subdiv-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    for (const Cage& cage : kCages)
        for (float distance : {4.f, 24.f}) {
            std::vector<Contender> all;
            for (const auto& [method, json] : methods) {
                Contender c;
                c.method = method;
                c.setting = json;
                std::ofstream(dir / "scene.json")
                    << R"({"render": {"resolution": [)" << width << ", " << height
                    << R"(], "render_space": "world"}, "camera": {"type": "perspective",
                        "position": [0.8, 1.4, )"
                    << distance << R"(], "look_at": [0, 0, 0], "fov": 30},
                        "shapes": [{"type": "subdiv", )"
                    << json << ", " << cage.json << "}]}";
                auto start = std::chrono::steady_clock::now();
                c.desc = std::make_unique<glint::SceneDescription>(
                    glint::loadScene((dir / "scene.json").string(), host, {}));
                c.accel = std::make_unique<glint::EmbreeScene>(*c.desc);
                c.build = seconds(start);
                // Which way "auto" took, in its setting.
                for (const glint::accel::SubdivisionChoice& choice : c.accel->subdivisionChoices())
                    c.setting += choice.refined
                                     ? " -> osd level " + std::to_string(choice.cost.level)
                                     : " -> embree";
                all.push_back(std::move(c));
            }
            const glint::Camera& cam = *all[0].desc->camera;
            const glint::RayCone cone = cam.pixelCone(width, height);
            std::vector<glint::Ray> rays;
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x)
                    rays.push_back(
                        cam.generateRay({float(x) + 0.5f, float(y) + 0.5f}, width, height));
            for (Contender& c : all) {
                c.hits.resize(rays.size());
                c.hit.resize(rays.size());
            }
            // Contenders alternate within each round, so that they share the machine's noise.
            for (int round = 0; round < repeats; ++round)
                for (Contender& c : all) {
                    auto start = std::chrono::steady_clock::now();
                    for (size_t k = 0; k < rays.size(); ++k)
                        c.hit[k] = c.accel->intersect(rays[k], 1e30f, &c.hits[k]);
                    c.best = std::min(c.best, seconds(start));
                }
            const Contender& ref = all[0];
            for (const Contender& c : all) {
                double sumPx = 0, maxPx = 0, sumDeg = 0, maxDeg = 0;
                long both = 0, either = 0, mismatch = 0;
                for (size_t k = 0; k < rays.size(); ++k) {
                    either += c.hit[k] || ref.hit[k];
                    mismatch += c.hit[k] != ref.hit[k];
                    if (!c.hit[k] || !ref.hit[k]) continue;
                    const glint::SurfaceHit &a = c.hits[k], &b = ref.hits[k];
                    // Facing more than 30 degrees apart, the two see different surfaces (either
                    // side of a silhouette or a crease): a mismatch, not a distance.
                    if (dot(a.ng, b.ng) < kSameSurface) {
                        ++mismatch;
                        continue;
                    }
                    ++both;
                    const double px =
                        std::abs(dot(glint::Vec3d(a.p) - glint::Vec3d(b.p), glint::Vec3d(b.ng))) /
                        double(cone.widthAt(b.t));
                    const double cosine = std::clamp(double(dot(a.ns, b.ns)), -1.0, 1.0);
                    const double deg = std::acos(cosine) * 180 / 3.14159265358979323846;
                    sumPx += px, sumDeg += deg;
                    maxPx = std::max(maxPx, px), maxDeg = std::max(maxDeg, deg);
                }
                std::string setting = c.setting;
                std::replace(setting.begin(), setting.end(), ',', ';');
                std::replace(setting.begin(), setting.end(), '"', '\'');
                std::fprintf(csv, "%s,%g,%s,%s,%zu,%.6g,%.6g,%lld,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                             cage.name, double(distance), c.method.c_str(), setting.c_str(),
                             rays.size(), c.best, c.build, (long long)c.accel->acceleratorBytes(),
                             both ? sumPx / double(both) : 0.0, maxPx,
                             both ? sumDeg / double(both) : 0.0, maxDeg,
                             either ? double(mismatch) / double(either) : 0.0);
            }
            std::printf("glint_bench_subdiv: %s at %g: %zu contenders\n", cage.name,
                        double(distance), all.size());
        }
    std::filesystem::remove_all(dir);
    return std::fclose(csv) == 0 ? 0 : 1;
}
