// SPDX-License-Identifier: Apache-2.0
#include "render/progress.h"

#include <unistd.h>

#include <string>

namespace glint {

namespace {
// A terminal bar redraws often enough to look alive; a log gets a line every few seconds.
constexpr auto kTerminalInterval = std::chrono::milliseconds(100);
constexpr auto kLogInterval = std::chrono::seconds(5);
constexpr int kBarWidth = 40;
}  // namespace

Progress::Progress(int totalUnits, bool enabled)
    : total_(totalUnits > 0 ? totalUnits : 1),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

void Progress::advance() {
    int done = ++done_;
    if (!enabled_) return;
    const int64_t interval =
        std::chrono::nanoseconds(terminal_ ? std::chrono::nanoseconds(kTerminalInterval)
                                           : std::chrono::nanoseconds(kLogInterval))
            .count();
    int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::steady_clock::now() - start_)
                      .count();
    int64_t last = lastPrintNs_.load(std::memory_order_relaxed);
    if (now - last < interval) return;
    // One thread wins the right to print; the others go back to rendering at once.
    if (!lastPrintNs_.compare_exchange_strong(last, now, std::memory_order_relaxed)) return;
    std::lock_guard lock(mutex_);
    print(done, false);
}

void Progress::finish() {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    print(done_.load(), true);
}

void Progress::print(int done, bool final) {
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    double fraction = double(done) / total_;
    double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    int percent = int(fraction * 100);
    if (terminal_) {
        int filled = int(fraction * kBarWidth);
        std::string bar(filled, '#');
        bar.resize(kBarWidth, ' ');
        std::fprintf(stderr, "\r[%s] %3d%%  %.1fs elapsed, ETA %.1fs ", bar.c_str(), percent,
                     elapsed, eta);
        if (final) std::fputc('\n', stderr);
    } else {
        if (percent == lastPercent_ && !final) return;
        lastPercent_ = percent;
        std::fprintf(stderr, "glint: render %d%% (%d/%d tiles), %.1fs elapsed, ETA %.1fs\n",
                     percent, done, total_, elapsed, eta);
    }
    std::fflush(stderr);
}

}  // namespace glint
