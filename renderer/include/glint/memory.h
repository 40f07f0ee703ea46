// SPDX-License-Identifier: Apache-2.0
// The process's memory budget (glint render --max-memory): what a size an input declares (a
// resolution, a mesh's arrays, a refinement level) is held to before anything is allocated for
// it, so that a hostile or mistaken size is one clear error rather than an exhausted machine.
#pragma once

#include <glint/api.h>

#include <cstdint>
#include <limits>
#include <string>

namespace glint {

/// The budget in bytes: what setMemoryBudget() set, else defaultMemoryBudget().
GLINT_API uint64_t memoryBudget();
/// Sets the budget (the host does, from --max-memory); 0 restores the default.
GLINT_API void setMemoryBudget(uint64_t bytes);
/// Three quarters of the machine's physical memory (sysconf), leaving the rest to the system
/// and to what Glint does not account for (Embree's BVH, the plugins' own state).
GLINT_API uint64_t defaultMemoryBudget();
/// `bytes` for people: "512 MiB", "1.50 GiB", "12 bytes".
GLINT_API std::string formatBytes(uint64_t bytes);

/// Empty when `bytes` fit in the budget; else the message that refuses them: `what` needs so
/// much, more than the budget, and how to raise it. For a plugin's params.error() at the key
/// that declared the size.
GLINT_API std::string memoryBudgetExceeded(uint64_t bytes, const std::string& what);

/// count * each, saturated at the largest uint64_t: a product of declared sizes that overflows
/// is certainly over any budget, never a small number that passes the check.
inline uint64_t bytesFor(uint64_t count, uint64_t each) {
    if (each != 0 && count > std::numeric_limits<uint64_t>::max() / each)
        return std::numeric_limits<uint64_t>::max();
    return count * each;
}

/// a + b, saturated as bytesFor() is.
inline uint64_t addBytes(uint64_t a, uint64_t b) {
    return a > std::numeric_limits<uint64_t>::max() - b ? std::numeric_limits<uint64_t>::max()
                                                        : a + b;
}

}  // namespace glint
