// SPDX-License-Identifier: Apache-2.0
// The command line as parsed (main.cpp), for the commands in files of their own.
#pragma once

#include "render/film_blocks.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace glint::cli {

// Exit statuses, documented in the usage text and the README.
constexpr int kExitUsage = 2;
constexpr int kExitInputError = 2;
/// A render stopped by a signal or --time-limit that wrote what it had.
constexpr int kExitStopped = 3;

struct UsageError {
    std::string message;
};

struct Args {
    std::string command;
    std::vector<std::string> positional;
    std::string output, stats;
    std::vector<std::string> pluginPaths;
    SceneOverrides overrides;
    bool quiet = false;
    /// --max-memory in bytes (glint/memory.h); nullopt: the default budget.
    std::optional<uint64_t> maxMemory;
    // Interruption, checkpoints and split renders (render_command.cpp, merge.cpp).
    std::optional<double> timeLimit;
    std::string checkpoint, resume;
    std::optional<double> checkpointEvery;
    std::optional<PixelWindow> crop;
    std::optional<std::pair<uint32_t, uint32_t>> samples;
};

int cmdRender(const Args& a);
int cmdMerge(const Args& a);

}  // namespace glint::cli
