// SPDX-License-Identifier: Apache-2.0
// A per-thread memo of the last texture-derived parameters a material computed. Integrators call
// a material several times at one hit (sample, eval for next-event estimation, pdf for MIS, the
// albedo AOV's fixed samples), each with the same TextureQuery; filtered image lookups cost far
// more than the shading itself, so the values of the last query are kept and reused while the
// query is the same.
#pragma once

#include <glint/texture.h>

#include <atomic>
#include <cstdint>

namespace glint::materials {

/// A key no other object of the process has had, for LookupCache: an object's address may be
/// reused by another object after it is deleted, its key is not.
inline uint64_t newLookupKey() {
    static std::atomic<uint64_t> next{1};
    return next.fetch_add(1, std::memory_order_relaxed);
}

template <typename Value>
class LookupCache {
  public:
    /// The cached value for (owner, q), or compute(q) stored in its place; `owner` is the
    /// calling object's newLookupKey().
    template <typename Compute>
    const Value& get(uint64_t owner, const TextureQuery& q, Compute&& compute) {
        if (!(owner_ == owner && same(query_, q))) {
            value_ = compute(q);
            owner_ = owner;
            query_ = q;
        }
        return value_;
    }

  private:
    // Equal values give equal lookups (a NaN, never equal, is simply looked up again).
    static bool same(const TextureQuery& a, const TextureQuery& b) {
        return a.uv.x == b.uv.x && a.uv.y == b.uv.y && a.duvdx.x == b.duvdx.x &&
               a.duvdx.y == b.duvdx.y && a.duvdy.x == b.duvdy.x && a.duvdy.y == b.duvdy.y &&
               a.p == b.p && a.uv1.x == b.uv1.x && a.uv1.y == b.uv1.y && a.duv1dx.x == b.duv1dx.x &&
               a.duv1dx.y == b.duv1dx.y && a.duv1dy.x == b.duv1dy.x && a.duv1dy.y == b.duv1dy.y;
    }

    uint64_t owner_ = 0;
    TextureQuery query_;
    Value value_{};
};

}  // namespace glint::materials
