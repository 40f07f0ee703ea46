// SPDX-License-Identifier: Apache-2.0
// What the loader fuzz targets share: the plugin host of the build tree, a memory budget, a
// private scratch directory, and the rule that a glint::Error is the expected way to refuse an
// input while any other exception is a finding (printed, then abort(), which libFuzzer and the
// replay driver both report as a crash). GLINT_FUZZ_VERBOSE=1 prints each refusal as well.
#pragma once

#include "fuzz_entry.h"
#include "host/plugin_host.h"

#include <glint/error.h>
#include <glint/memory.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace glint::fuzz {

/// The memory budget (--max-memory) every input is loaded under. Work grows with the sizes an
/// input declares (a subdiv level of 8 refines a cube into 393,216 quads, 16 s under the
/// sanitizers), and the budget is what bounds them: at 4 MiB the largest input it allows loads in
/// about a quarter of a second there, well under the 1 s hang threshold, while every seed of the
/// corpus still fits. The checks are the same code the default budget runs.
constexpr uint64_t kFuzzMemoryBudget = uint64_t(4) << 20;

/// Every plugin of the build tree, loaded once per process (which also sets the budget).
inline const PluginHost& host() {
    static PluginHost* instance = [] {
        setMemoryBudget(kFuzzMemoryBudget);
        auto* h = new PluginHost;
        h->discover({GLINT_FUZZ_PLUGIN_DIR});
        return h;
    }();
    return *instance;
}

/// Where scratch folders go: /dev/shm when it is there, else the system temp directory. Every
/// input is written to a file for the loaders that read files, and on a disk-backed /tmp
/// creating and truncating that file took longer than loading a small scene (3x the time per
/// input of a one-line POV-Ray scene); in memory it costs next to nothing.
inline std::filesystem::path scratchParent() {
    std::error_code ec;
    const std::filesystem::path shm = "/dev/shm";
    if (std::filesystem::is_directory(shm, ec) && ::access(shm.c_str(), W_OK | X_OK) == 0)
        return shm;
    return std::filesystem::temp_directory_path();
}

/// An empty directory of this process's own under scratchParent(), removed at exit: the scene's
/// relative paths resolve there, so a fuzzed scene finds no files of the build tree.
inline const std::filesystem::path& scratchDir() {
    struct Scratch {
        std::filesystem::path dir = scratchParent() / ("glint-fuzz-" + std::to_string(::getpid()));
        Scratch() { std::filesystem::create_directories(dir); }
        Scratch(const Scratch&) = delete;
        Scratch& operator=(const Scratch&) = delete;
        ~Scratch() {
            std::error_code ec;
            std::filesystem::remove_all(dir, ec);
        }
    };
    static const Scratch scratch;
    return scratch.dir;
}

/// Writes the input to `name` in the scratch folder, for a loader that reads files, and
/// returns its path. A failed write aborts: a fault of the harness, not of the loader.
inline std::string writeScratchFile(const char* target, const char* name, const uint8_t* data,
                                    size_t size) {
    std::string path = (scratchDir() / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) {
        std::fprintf(stderr, "%s: cannot write %s\n", target, path.c_str());
        std::abort();
    }
    return path;
}

/// Runs `load`; a glint::Error is an expected outcome, anything else aborts.
template <typename F>
void expectOnlyGlintErrors(const char* target, F&& load) {
    try {
        load();
    } catch (const Error& e) {
        // The loader refused the input with a file:line:col message: what it should do.
        static const bool verbose = std::getenv("GLINT_FUZZ_VERBOSE") != nullptr;
        if (verbose) std::fprintf(stderr, "%s: refused: %s\n", target, e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: exception other than glint::Error: %s\n", target, e.what());
        std::abort();
    } catch (...) {
        std::fprintf(stderr, "%s: exception of unknown type\n", target);
        std::abort();
    }
}

}  // namespace glint::fuzz
