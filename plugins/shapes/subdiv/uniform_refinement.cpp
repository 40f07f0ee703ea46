// SPDX-License-Identifier: Apache-2.0
#include "uniform_refinement.h"

#include "osd_refiner.h"

#include <string>
#include <utility>

namespace glint::shapes::subdiv {

UniformRefinement::UniformRefinement(std::shared_ptr<const SubdivisionCage> cage, int deepest,
                                     FileLoc loc)
    : cage_(std::move(cage)), deepest_(deepest), loc_(std::move(loc)) {}

const TriangleMesh& UniformRefinement::uniform(int level) const {
    if (level < 1 || level > deepest_)
        throwError(loc_, "the host asked for uniform level " + std::to_string(level) +
                             " of a cage refined to 1 to " + std::to_string(deepest_));
    // The host builds from one thread, but a plugin cannot rely on its callers' threading.
    const std::lock_guard<std::mutex> lock(mutex_);
    auto it = meshes_.find(level);
    if (it == meshes_.end())
        it = meshes_
                 .emplace(level,
                          std::make_unique<const TriangleMesh>(refineToLimit(*cage_, level, loc_)))
                 .first;
    return *it->second;
}

}  // namespace glint::shapes::subdiv
