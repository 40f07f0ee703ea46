// SPDX-License-Identifier: Apache-2.0
// Where a CSG node's walk stopped, kept so that the next call along the same ray resumes it.
//
// A caller stepping tMin from hit to hit along one ray (a parent CSG node, transmissive shadows)
// would otherwise have the node restart its walk for every crossing, which for nested CSG walks
// every operand again for every crossing of its parent: exponential in the depth. Resuming
// also continues past the whole group of coincident crossings the last hit belonged to, which a
// restart could not reassemble from the members after tMin alone (a restart still starts past
// the members before the hit).
#pragma once

#include <glint/glint.h>

#include "csg_walk.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace glint::shapes {

/// Each thread owns one cache (thisThread()), whose slots it lends to CSG nodes, one per node,
/// keyed by the node's id (unlike its address, never reused by a later node). Slots are few (a
/// tree a few dozen nodes deep touches that many): a node that finds none takes the next one
/// round robin, evicting whichever node held it, which then restarts its walk.
class ResumeCache {
  public:
    static ResumeCache& thisThread() {
        thread_local ResumeCache cache;
        return cache;
    }

    /// The walks and result that `node` stored for `ray` at t == tMin, copied into `w`; false
    /// (w untouched) when it stored none there. Either way the node's stored walk is used up.
    bool take(uint64_t node, const glint::Ray& ray, float tMin, size_t operands, OperandWalks& w,
              bool* result) {
        Slot* slot = find(node);
        if (!slot) return false;
        bool resumes = slot->walks.size() == operands && slot->t == tMin && slot->ray.o == ray.o &&
                       slot->ray.d == ray.d;
        if (resumes) {
            for (size_t i = 0; i < operands; ++i) w[i] = slot->walks[i];
            *result = slot->result;
        }
        slot->walks.clear();  // used up, or stale
        return resumes;
    }

    /// Stores the walks of `node` just past its hit at `t` along `ray`, with the result there.
    void store(uint64_t node, const glint::Ray& ray, float t, bool result, OperandWalks& w,
               size_t operands) {
        Slot* slot = find(node);
        if (!slot) {
            slot = &slots_[next_++ % kSlots];
            slot->node = node;
            slot->walks.clear();
        }
        slot->ray = ray;
        slot->t = t;
        slot->result = result;
        slot->walks.assign(&w[0], &w[0] + operands);
    }

  private:
    struct Slot {
        uint64_t node = 0;  // the id of the node holding the slot; ids start at 1
        glint::Ray ray;
        float t = 0;  // the t last reported: a call with tMin == t resumes
        bool result = false;
        std::vector<OperandWalk> walks;
    };
    static constexpr unsigned kSlots = 64;

    Slot* find(uint64_t node) {
        for (Slot& s : slots_)
            if (s.node == node) return &s;
        return nullptr;
    }

    Slot slots_[kSlots];
    unsigned next_ = 0;
};

}  // namespace glint::shapes
