// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/integrator.h>

#include <cstdint>
#include <string>

namespace glint {

struct RunStatistics {
    double parseSeconds = 0, buildSeconds = 0, renderSeconds = 0;
    /// CPU time (user + system, all threads) of the BVH build and the render: what a peer's
    /// in-process timing measures, without the process start, the scene parse or the output.
    double renderCpuSeconds = 0;
    RayStats rays;
    int64_t acceleratorBytes = 0;
    int threads = 0, spp = 0, width = 0, height = 0;
    uint64_t seed = 0, nonFiniteSamples = 0;
    std::string scene, integrator;
};

/// CPU time this process has used so far (user + system, all threads), in seconds.
double processCpuSeconds();

/// Peak resident memory of this process, in bytes.
int64_t peakMemoryBytes();

/// Throws glint::Error naming `path` when a statistics file could not be written there; called
/// before rendering so that a bad path fails before any output is touched.
void checkStatisticsPath(const std::string& path);

/// Writes the statistics as JSON (temporary file, then rename). Throws glint::Error naming the
/// file on failure.
void writeStatistics(const RunStatistics& stats, const std::string& path);

}  // namespace glint
