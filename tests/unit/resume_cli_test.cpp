// SPDX-License-Identifier: Apache-2.0
// Interruption, checkpoints, resume, split and merge through the real program: exit statuses,
// the files left behind, and pixels against one uninterrupted render.
#include "render/checkpoint.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// The Gaussian filter, a frame that is not a whole number of 16-pixel blocks, the path tracer.
// Float EXR with every AOV, so that the files hold the film's numbers as they are.
std::string sceneJson(int spp, int seed = 3) {
    return R"({
      "integrator": {"type": "path", "max_depth": 4},
      "render": {"resolution": [56, 40], "spp": )" +
           std::to_string(spp) + R"(, "filter": "gaussian", "seed": )" + std::to_string(seed) +
           R"(},
      "output": {"type": "oiio", "half": false, "aovs": ["albedo", "normal", "depth", "spp"]},
      "camera": {"type": "perspective", "position": [0, 2, 4], "look_at": [0, 0.4, 0], "fov": 45},
      "materials": [
        {"name": "glass", "type": "classic", "transmission": 0.9, "ior": 1.5, "fresnel": true},
        {"name": "floor", "type": "classic", "pigment": [0.8, 0.7, 0.5]}],
      "lights": [{"type": "point", "position": [3, 5, 4]}],
      "shapes": [
        {"type": "sphere", "material": "glass", "center": [0, 0.6, 0], "radius": 0.6},
        {"type": "plane", "material": "floor"}]
    })";
}

struct Exr {
    int width = 0, height = 0;
    std::vector<std::string> channels;
    std::vector<float> pixels;
    OIIO::ImageSpec spec;
    /// Channel `name` of every pixel.
    std::vector<float> channel(const std::string& name) const {
        std::vector<float> out;
        for (size_t c = 0; c < channels.size(); ++c)
            if (channels[c] == name)
                for (size_t p = 0; p < size_t(width) * size_t(height); ++p)
                    out.push_back(pixels[p * channels.size() + c]);
        return out;
    }
};

Exr readExr(const std::string& path) {
    Exr e;
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) {
        ADD_FAILURE() << "cannot read " << path;
        return e;
    }
    e.spec = in->spec();
    e.width = e.spec.width;
    e.height = e.spec.height;
    e.channels = e.spec.channelnames;
    e.pixels.resize(size_t(e.width) * size_t(e.height) * e.channels.size());
    EXPECT_TRUE(in->read_image(0, 0, 0, -1, OIIO::TypeFloat, e.pixels.data()));
    return e;
}

/// Every channel of `reference` (by name) in `other`, bit for bit.
void expectSamePixels(const std::string& reference, const std::string& other) {
    const Exr a = readExr(reference), b = readExr(other);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    for (const std::string& name : a.channels) {
        const std::vector<float> x = a.channel(name), y = b.channel(name);
        ASSERT_EQ(x.size(), y.size()) << other << " lacks channel " << name;
        size_t differing = 0;
        for (size_t i = 0; i < x.size(); ++i)
            differing += std::bit_cast<uint32_t>(x[i]) != std::bit_cast<uint32_t>(y[i]);
        EXPECT_EQ(differing, 0u) << name << " of " << other << " against " << reference;
    }
}

/// Starts glint with `args`, its output into `log`, with extra environment `env` ("K=V").
pid_t spawnGlint(const std::vector<std::string>& args, const std::string& log,
                 const std::vector<std::string>& env = {}) {
    pid_t pid = fork();
    if (pid == 0) {
        for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
        FILE* out = std::freopen(log.c_str(), "w", stdout);
        if (out) dup2(fileno(stdout), STDERR_FILENO);
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(GLINT_TEST_GLINT_EXE));
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(GLINT_TEST_GLINT_EXE, argv.data());
        _exit(127);
    }
    return pid;
}

/// The exit status, or 128 + the signal that ended it.
int waitFor(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Waits until `path` exists (the render has got that far), at most `seconds`.
bool waitForFile(const std::string& path, double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
        if (fs::exists(path)) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

class ResumeCli : public ::testing::TestWithParam<int> {};

TEST_P(ResumeCli, TimeLimitStopsWritesAndResumesBitIdentical) {
    const std::string threads = std::to_string(GetParam());
    if (GetParam() > 1 && std::thread::hardware_concurrency() < 2)
        GTEST_SKIP() << "\n*** NOT TESTED: one hardware thread; 2-thread resume UNVERIFIED ***";
    const std::string dir = glint::test::makeTempDir();
    const std::string s = dir + "/s.json";
    // Enough samples that one render takes about 20 times the limit of 0.1 s on this machine
    // (2 s at one thread): stopped several times even on a much faster one.
    constexpr int kSpp = 640;
    glint::test::writeFile(s, sceneJson(kSpp));
    auto ref = glint::test::runGlint("render '" + s + "' -q --threads " + threads + " -o '" + dir +
                                     "/ref.exr'");
    ASSERT_EQ(ref.status, 0) << ref.output;

    const std::string common =
        "render '" + s + "' -q --threads " + threads + " -o '" + dir + "/out.exr' ";
    auto first =
        glint::test::runGlint(common + "--checkpoint '" + dir + "/c.state' --time-limit 0.1");
    ASSERT_EQ(first.status, 3) << "a render that runs out of time exits with 3\n" << first.output;
    EXPECT_NE(first.output.find("stopped at the time limit after"), std::string::npos)
        << first.output;
    EXPECT_FALSE(fs::exists(dir + "/out.exr")) << "a stopped render writes no final image";
    const Exr partial = readExr(dir + "/out.partial.exr");
    EXPECT_EQ(partial.spec.get_string_attribute("glint:status"), "stopped at the time limit");
    EXPECT_NE(partial.spec.get_string_attribute("glint:settings")
                  .find("spp=" + std::to_string(kSpp) + "\n"),
              std::string::npos);
    EXPECT_NE(partial.spec.get_string_attribute("glint:progress").find("% of the samples"),
              std::string::npos);
    double samples = 0;
    for (float n : partial.channel("spp")) samples += n;
    EXPECT_GT(samples, 0.0) << "the render stopped before its first sample";
    EXPECT_LT(samples, double(kSpp) * 56 * 40) << "the partial image has every sample";

    // Each resumed run gets half as long again as the last: on a loaded machine a run may get
    // little of its 0.1 s, and a fixed limit could then need hundreds of runs; growing, the
    // runs end in a few dozen at most however slow the machine, and still stop several times.
    int runs = 1;
    double limit = 0.1;
    for (; runs < 60; ++runs, limit *= 1.5) {
        auto again = glint::test::runGlint(common + "--resume '" + dir + "/c.state' --time-limit " +
                                           std::to_string(limit));
        if (again.status == 0) break;
        ASSERT_EQ(again.status, 3) << again.output;
    }
    EXPECT_GE(runs, 3) << "the render should have been stopped at least twice";
    expectSamePixels(dir + "/ref.exr", dir + "/out.exr");
}

INSTANTIATE_TEST_SUITE_P(ResumeCli, ResumeCli, ::testing::Values(1, 2));

TEST(ResumeCliSignals, SigintStopsWithinASecondAndWritesWhatItHas) {
    const std::string dir = glint::test::makeTempDir();
    const std::string s = dir + "/s.json";
    glint::test::writeFile(s, sceneJson(1 << 16));
    // Checkpoints every 0.2 s: the first one says the render is under way.
    pid_t pid = spawnGlint({"render", s, "-q", "-o", dir + "/out.exr", "--checkpoint",
                            dir + "/c.state", "--checkpoint-every", "0.2"},
                           dir + "/log");
    ASSERT_TRUE(waitForFile(dir + "/c.state", 60)) << glint::test::readFile(dir + "/log");
    const auto signalled = Clock::now();
    kill(pid, SIGINT);
    const int status = waitFor(pid);
    const double seconds = std::chrono::duration<double>(Clock::now() - signalled).count();
    EXPECT_EQ(status, 3) << glint::test::readFile(dir + "/log");
    // Within a second of rendering; the writes and a loaded machine get two more.
    EXPECT_LT(seconds, 3.0);
    const Exr partial = readExr(dir + "/out.partial.exr");
    EXPECT_EQ(partial.spec.get_string_attribute("glint:status"), "interrupted by SIGINT");
    EXPECT_EQ(partial.channel("spp").size(), size_t(56 * 40));
    EXPECT_NO_THROW(glint::readState(dir + "/c.state"));

    // The checkpoint resumes only the render it is of.
    auto otherSpp = glint::test::runGlint("render '" + s + "' -q --spp 1000 -o '" + dir +
                                          "/x.exr' --resume '" + dir + "/c.state'");
    EXPECT_EQ(otherSpp.status, 2);
    EXPECT_NE(otherSpp.output.find("c.state: error: cannot resume this render: its settings "
                                   "differ: spp=65536 there, spp=1000 here"),
              std::string::npos)
        << otherSpp.output;
    const std::string other = dir + "/other.json";
    glint::test::writeFile(other, sceneJson(1 << 16) + "\n");
    auto otherScene = glint::test::runGlint("render '" + other + "' -q -o '" + dir +
                                            "/x.exr' --resume '" + dir + "/c.state'");
    EXPECT_EQ(otherScene.status, 2);
    EXPECT_NE(otherScene.output.find("cannot resume this render: it is of another scene"),
              std::string::npos)
        << otherScene.output;
    glint::RenderState st = glint::readState(dir + "/c.state");
    st.version = "0.0.1";
    glint::writeState(st, dir + "/old.state");
    auto otherVersion = glint::test::runGlint("render '" + s + "' -q -o '" + dir +
                                              "/x.exr' --resume '" + dir + "/old.state'");
    EXPECT_EQ(otherVersion.status, 2);
    EXPECT_NE(otherVersion.output.find("it was written by Glint 0.0.1, this is Glint"),
              std::string::npos)
        << otherVersion.output;
    EXPECT_FALSE(fs::exists(dir + "/x.exr"));
}

TEST(ResumeCliSignals, ASignalOrACrashWhileWritingLeavesThePreviousFiles) {
    const std::string dir = glint::test::makeTempDir();
    const std::string s = dir + "/s.json";
    glint::test::writeFile(s, sceneJson(1 << 16));
    const std::string ckpt = dir + "/c.state", partial = dir + "/out.partial.exr";
    auto made = glint::test::runGlint("render '" + s + "' -q -o '" + dir + "/out.exr' " +
                                      "--checkpoint '" + ckpt + "' --time-limit 0.3");
    ASSERT_EQ(made.status, 3) << made.output;
    const std::string previousCheckpoint = glint::test::readFile(ckpt),
                      previousImage = glint::test::readFile(partial);

    // The stop writes the checkpoint first; it is held complete but not yet renamed while a
    // second SIGINT arrives, which must end the process at once.
    const std::string hold = "GLINT_TEST_HOLD_WRITE_MS=5000";
    pid_t pid = spawnGlint(
        {"render", s, "-q", "-o", dir + "/out.exr", "--resume", ckpt, "--time-limit", "0.3"},
        dir + "/log", {hold});
    // The temporary appears beside the checkpoint when the write begins.
    auto writing = [&] {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().filename().string().starts_with(".c.tmp-")) return true;
        return false;
    };
    const auto end = Clock::now() + std::chrono::seconds(60);
    while (!writing() && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(writing()) << glint::test::readFile(dir + "/log");
    kill(pid, SIGINT);  // the first: the render is already stopping, nothing changes
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, SIGINT);
    EXPECT_EQ(waitFor(pid), 128 + SIGINT) << glint::test::readFile(dir + "/log");
    EXPECT_EQ(glint::test::readFile(ckpt), previousCheckpoint)
        << "the second signal touched the checkpoint";
    EXPECT_EQ(glint::test::readFile(partial), previousImage)
        << "the second signal touched the image";

    // A crash (SIGKILL) mid-write likewise leaves the previous checkpoint, which still resumes.
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().starts_with(".c.tmp-")) fs::remove(e.path());
    pid = spawnGlint(
        {"render", s, "-q", "-o", dir + "/out.exr", "--resume", ckpt, "--time-limit", "0.3"},
        dir + "/log", {hold});
    while (!writing() && Clock::now() < end)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(pid, SIGKILL);
    EXPECT_EQ(waitFor(pid), 128 + SIGKILL);
    EXPECT_EQ(glint::test::readFile(ckpt), previousCheckpoint);

    // A checkpoint cut short is refused by name, and the whole one beside it still resumes.
    const std::string cut = dir + "/cut.state";
    glint::test::writeFile(cut, previousCheckpoint.substr(0, previousCheckpoint.size() / 2));
    auto refused = glint::test::runGlint("render '" + s + "' -q -o '" + dir + "/out.exr' " +
                                         "--resume '" + cut + "'");
    EXPECT_EQ(refused.status, 2);
    EXPECT_NE(refused.output.find("cut.state: error: not a usable Glint checkpoint: it is "
                                  "truncated"),
              std::string::npos)
        << refused.output;
    auto resumed = glint::test::runGlint("render '" + s + "' -q -o '" + dir + "/out.exr' " +
                                         "--resume '" + ckpt + "' --time-limit 0.3");
    EXPECT_EQ(resumed.status, 3) << resumed.output;
}

TEST(MergeCli, FourCropsByThreeSampleRangesMakeTheSingleRender) {
    const std::string dir = glint::test::makeTempDir();
    const std::string s = dir + "/s.json";
    glint::test::writeFile(s, sceneJson(12));
    auto ref = glint::test::runGlint("render '" + s + "' -q -o '" + dir + "/ref.exr'");
    ASSERT_EQ(ref.status, 0) << ref.output;
    const char* crops[] = {"0,0,29,17", "29,0,56,17", "0,17,29,40", "29,17,56,40"};
    const char* ranges[] = {"0:5", "5:7", "7:12"};
    std::vector<std::string> parts;
    for (const char* c : crops)
        for (const char* r : ranges) {
            parts.push_back(dir + "/p" + std::to_string(parts.size()) + ".state");
            auto part = glint::test::runGlint("render '" + s + "' -q --crop " + c + " --samples " +
                                              r + " --checkpoint '" + parts.back() + "'");
            ASSERT_EQ(part.status, 0) << part.output;
        }
    auto merge = [&](const std::vector<std::string>& files, const std::string& out) {
        std::string args = "merge -q -o '" + out + "'";
        for (const std::string& f : files) args += " '" + f + "'";
        return glint::test::runGlint(args);
    };
    auto merged = merge(parts, dir + "/merged.exr");
    ASSERT_EQ(merged.status, 0) << merged.output;
    expectSamePixels(dir + "/ref.exr", dir + "/merged.exr");

    std::vector<std::string> gap = parts;
    gap.erase(gap.begin() + 4);  // the second crop's samples 5:7
    auto gapped = merge(gap, dir + "/gap.exr");
    EXPECT_EQ(gapped.status, 2);
    EXPECT_NE(gapped.output.find("p5.state: error: gap: no part holds samples 5:7 of pixels "
                                 "29,0,56,17"),
              std::string::npos)
        << gapped.output;
    std::vector<std::string> overlap = parts;
    overlap.push_back(dir + "/extra.state");
    ASSERT_EQ(glint::test::runGlint("render '" + s + "' -q --crop 20,0,40,10 --samples 6:9 " +
                                    "--checkpoint '" + overlap.back() + "'")
                  .status,
              0);
    auto overlapped = merge(overlap, dir + "/overlap.exr");
    EXPECT_EQ(overlapped.status, 2);
    EXPECT_NE(overlapped.output.find("extra.state: error: overlap: this part and"),
              std::string::npos)
        << overlapped.output;
    std::vector<std::string> seeds = parts;
    const std::string s6 = dir + "/s6.json";
    glint::test::writeFile(s6, sceneJson(12, 6));
    seeds[3] = dir + "/seed6.state";
    ASSERT_EQ(glint::test::runGlint("render '" + s6 + "' -q --crop 29,0,56,17 --samples 0:5 " +
                                    "--checkpoint '" + seeds[3] + "'")
                  .status,
              0);
    auto seeded = merge(seeds, dir + "/seeds.exr");
    EXPECT_EQ(seeded.status, 2);
    EXPECT_NE(seeded.output.find("seed6.state: error: does not fit part"), std::string::npos)
        << seeded.output;
    for (const char* out : {"gap.exr", "overlap.exr", "seeds.exr"})
        EXPECT_FALSE(fs::exists(dir + "/" + out)) << out;
}

}  // namespace
