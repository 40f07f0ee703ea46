// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>

namespace glint {

/// Reports render progress on stderr: a bar with ETA when stderr is a terminal, plain lines at
/// most every few seconds otherwise (logs stay readable). Thread-safe.
class Progress {
  public:
    Progress(int totalUnits, bool enabled);
    void advance();
    void finish();

  private:
    void print(int done, bool final);
    int total_;
    bool enabled_, terminal_;
    std::atomic<int> done_{0};
    std::mutex mutex_;
    std::chrono::steady_clock::time_point start_;
    /// Nanoseconds since start_ of the last print; read without the lock by advance().
    std::atomic<int64_t> lastPrintNs_{0};
    int lastPercent_ = -1;
};

}  // namespace glint
