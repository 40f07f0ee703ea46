// SPDX-License-Identifier: Apache-2.0
// The subdiv shape's offer to the host for "auto": OpenSubdiv's uniform refinement of its cage,
// refined to the level the host asks for when it asks (the host knows the camera, the plugin
// builds before it), and kept for the shape's life.
#pragma once

#include <glint/shape.h>

#include <map>
#include <memory>
#include <mutex>

namespace glint::shapes::subdiv {

class UniformRefinement final : public SubdivisionRefinement {
  public:
    /// `deepest`: the deepest level the memory budget allows (1 or more); errors at `loc`.
    UniformRefinement(std::shared_ptr<const SubdivisionCage> cage, int deepest, FileLoc loc);
    int maxLevel() const override { return deepest_; }
    const TriangleMesh& uniform(int level) const override;

  private:
    std::shared_ptr<const SubdivisionCage> cage_;
    int deepest_;
    FileLoc loc_;
    mutable std::mutex mutex_;
    mutable std::map<int, std::unique_ptr<const TriangleMesh>> meshes_;
};

}  // namespace glint::shapes::subdiv
