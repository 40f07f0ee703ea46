// SPDX-License-Identifier: Apache-2.0
#include <glint/memory.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <iterator>

namespace glint {

namespace {

// 0: not set, the default applies. Atomic: plugins may check sizes from worker threads.
std::atomic<uint64_t> budget{0};

}  // namespace

uint64_t defaultMemoryBudget() {
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    // A system that will not say has at least what a machine that renders at all has.
    if (pages <= 0 || pageSize <= 0) return uint64_t(4) << 30;
    return bytesFor(uint64_t(pages), uint64_t(pageSize)) / 4 * 3;
}

uint64_t memoryBudget() {
    const uint64_t set = budget.load(std::memory_order_relaxed);
    return set != 0 ? set : defaultMemoryBudget();
}

void setMemoryBudget(uint64_t bytes) {
    budget.store(bytes, std::memory_order_relaxed);
}

std::string formatBytes(uint64_t bytes) {
    static const char* const kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(bytes) + " bytes";
    double value = double(bytes) / 1024;
    size_t unit = 0;
    while (value >= 1024 && unit + 1 < std::size(kUnits)) {
        value /= 1024;
        ++unit;
    }
    char text[32];
    // Whole numbers as they are (what --max-memory 512M reads back as); else 3 figures.
    if (value == std::floor(value))
        std::snprintf(text, sizeof text, "%.0f %s", value, kUnits[unit]);
    else
        std::snprintf(text, sizeof text, "%.3g %s", value, kUnits[unit]);
    return text;
}

std::string memoryBudgetExceeded(uint64_t bytes, const std::string& what) {
    const uint64_t limit = memoryBudget();
    if (bytes <= limit) return {};
    // The least whole number of GiB that holds it, as a suggestion the user can type.
    const uint64_t gib = uint64_t(1) << 30;
    const uint64_t suggestion = bytes / gib + 1;
    const bool set = budget.load(std::memory_order_relaxed) != 0;
    // The exact bytes too: 3 figures may round the need to the limit it exceeds.
    return what + " needs " + formatBytes(bytes) + " (" + std::to_string(bytes) +
           " bytes), more than the memory limit of " + formatBytes(limit) +
           (set ? " (--max-memory)" : " (by default 3/4 of physical memory)") +
           "; raise it with --max-memory SIZE, e.g. --max-memory " + std::to_string(suggestion) +
           "G";
}

}  // namespace glint
