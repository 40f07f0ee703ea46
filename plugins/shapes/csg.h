// SPDX-License-Identifier: Apache-2.0
// Constructive solid geometry shared by the union, intersection, difference and merge plugins
// (POV-Ray's four CSG objects). A CSG tree is one Shape with one primitive: Embree sees a single
// user geometry bounded by the tree's bounds, and intersect() classifies the ray against the
// children itself.
//
// Robust classification walks each child's crossings along the ray (child.intersect with tMin =
// the previous crossing: solids report every crossing, outward normals tell entering from
// leaving). A child's state on an interval is read from the crossing that ends it (inside iff
// that crossing is leaving), never from inside(origin): a ray spawned on a surface starts within
// that surface's rounding error, where point classification is a coin toss. Crossings of
// different children whose t lie within their combined error bounds are applied as one group,
// so coincident surfaces (a box minus a box sharing a face, spheres touching) change the result
// once or not at all: no speckles, and no magic epsilon -- the tolerance is each hit's own error
// bound projected on the ray.
#pragma once

#include <glint/glint.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace glint_csg {

using glint::Vec3d;
using glint::Vec3f;

enum class Operation { Union, Intersection, Difference, Merge };

inline const char* operationName(Operation op) {
    switch (op) {
        case Operation::Union:
            return "union";
        case Operation::Intersection:
            return "intersection";
        case Operation::Difference:
            return "difference";
        case Operation::Merge:
            return "merge";
    }
    return "csg";
}

/// A few elements on the stack, the rest on the heap: one per child, per ray.
template <typename T, size_t N>
class SmallArray {
  public:
    explicit SmallArray(size_t n) {
        if (n > N) {
            heap_ = std::make_unique<T[]>(n);
            data_ = heap_.get();
        }
    }
    T& operator[](size_t i) { return data_[i]; }

  private:
    T inline_[N];
    std::unique_ptr<T[]> heap_;
    T* data_ = inline_;
};

/// Bounds of a child's bounds placed by `parentFromChild`, padded by the rounding that
/// Transform::point(p, pError, ...) adds to hit points it maps: (gammaD(4) + eps) of the
/// magnitude sum and half an ulp of the result, both within gamma(3) of the magnitude sum
/// (which is at least the result's magnitude). The mapped error boxes themselves are inside the
/// mapped bounds, since the child's bounds contain them.
inline glint::Bounds3f placedBounds(const glint::ChildShape& c, const glint::Bounds3f& b) {
    if (c.identity || b.empty()) return b;
    glint::Bounds3f r = c.parentFromChild.bounds(b);
    const auto& m = c.parentFromChild.matrix().m;
    for (int i = 0; i < 3; ++i) {
        double magnitude = std::abs(m[i][3]);
        for (int j = 0; j < 3; ++j)
            magnitude += std::abs(m[i][j]) * std::max(std::abs(b.lower[j]), std::abs(b.upper[j]));
        float pad = glint::nextFloatUp(glint::gamma(3) * float(magnitude));
        r.lower[i] = glint::nextFloatDown(r.lower[i] - pad);
        r.upper[i] = glint::nextFloatUp(r.upper[i] + pad);
    }
    return r;
}

class Csg final : public glint::Shape {
  public:
    Csg(Operation op, glint::IntersectMethod method, std::vector<glint::ChildShape> children)
        : op_(op), method_(method), children_(std::move(children)) {
        for (const glint::ChildShape& c : children_)
            curvatureScale_.push_back(glint::curvatureRadiusScale(c.parentFromChild));
    }

    static glint::Object* create(Operation op, const glint::ParamDict& params) {
        std::vector<glint::ChildShape> children = params.getShapes("children");
        glint::IntersectMethod method = params.getMethod();
        if (children.size() < 2)
            params.error("children", std::string(operationName(op)) +
                                         " needs at least 2 shapes, got " +
                                         std::to_string(children.size()));
        // A union only groups surfaces; the others classify points and need closed solids.
        if (op != Operation::Union)
            for (size_t i = 0; i < children.size(); ++i)
                if (!children[i].shape->isSolid())
                    params.error("children", "shape " + std::to_string(i + 1) + " ('" +
                                                 children[i].typeName + "', line " +
                                                 std::to_string(children[i].loc.line) +
                                                 ") is not a solid: " + operationName(op) +
                                                 " needs closed solids (or half-spaces; a "
                                                 "union keeps interior surfaces, use merge)");
        return new Csg(op, method, std::move(children));
    }

    // A union reports every surface of its operands, interior ones included, so a CSG walking
    // its crossings would misread inside and outside: as an operand it must be a merge.
    bool isSolid() const override { return op_ != Operation::Union; }

    bool inside(const glint::Vec3d& p) const override {
        SmallArray<bool, 16> in(children_.size());
        for (size_t i = 0; i < children_.size(); ++i) {
            const auto& c = children_[i];
            in[i] = c.shape->inside(c.identity ? p : c.childFromParent.point(p));
        }
        return combine([&](size_t i) { return in[i]; });
    }

    bool bounded() const override {
        switch (op_) {
            case Operation::Union:
            case Operation::Merge:
                for (const auto& c : children_)
                    if (!c.shape->bounded()) return false;
                return true;
            case Operation::Intersection:
                for (const auto& c : children_)
                    if (c.shape->bounded()) return true;
                return false;
            case Operation::Difference:
                return children_[0].shape->bounded();
        }
        return true;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        if (op_ == Operation::Difference) return childBounds(children_[0]);
        if (op_ != Operation::Intersection) {
            glint::Bounds3f b;
            for (const auto& c : children_) b.extend(childBounds(c));
            return b;
        }
        glint::Bounds3f b;
        bool any = false;
        for (const auto& c : children_) {
            if (!c.shape->bounded()) continue;
            glint::Bounds3f cb = childBounds(c);
            if (!any) {
                b = cb;
                any = true;
                continue;
            }
            b.lower = glint::max(b.lower, cb.lower);
            b.upper = glint::min(b.upper, cb.upper);
        }
        // Disjoint operands: the intersection is empty and can never be hit, but the host wants
        // a real box; a point there costs nothing.
        if (b.empty()) b.upper = b.lower = glint::min(b.lower, b.upper);
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (op_ == Operation::Union) return intersectUnion(ray, tMin, tMax, hit);
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        return intersectRobust(ray, tMin, tMax, hit);
    }

    bool occluded(uint32_t prim, const glint::Ray& ray, float tMin, float tMax) const override {
        if (op_ == Operation::Union) {
            for (const auto& c : children_)
                if (childOccluded(c, childRay(c, ray), tMin, tMax)) return true;
            return false;
        }
        glint::ShapeHit hit;
        return intersect(prim, ray, tMin, tMax, &hit);
    }

  private:
    /// One child's walk along the ray: its ray in child space and its next crossing.
    struct Walk {
        glint::Ray ray;
        Vec3f oError;  // rounding bound of ray.o mapped into child space (0 when identity)
        bool hasNext = false;
        bool nextLeaving = false;
        float nextErrT = 0;
        glint::ShapeHit next;
        bool inside = false;  // state on the interval the walk is in
    };

    /// A crossing that may become the reported hit.
    struct Candidate {
        bool valid = false;
        size_t child = 0;
        glint::ShapeHit hit;
    };

    glint::Bounds3f childBounds(const glint::ChildShape& c) const {
        glint::Bounds3f b;
        for (uint32_t p = 0; p < c.shape->primitiveCount(); ++p) b.extend(c.shape->bounds(p));
        return placedBounds(c, b);
    }

    static glint::Ray childRay(const glint::ChildShape& c, const glint::Ray& ray) {
        // The direction is not renormalised, so t means the same in both spaces.
        if (c.identity) return ray;
        return {c.childFromParent.point(ray.o), c.childFromParent.vector(ray.d)};
    }

    // Closest crossing of any of the child's primitives.
    static bool childIntersect(const glint::ChildShape& c, const glint::Ray& ray, float tMin,
                               float tMax, glint::ShapeHit* hit) {
        bool any = false;
        for (uint32_t p = 0; p < c.shape->primitiveCount(); ++p)
            if (c.shape->intersect(p, ray, tMin, tMax, hit)) {
                any = true;
                tMax = hit->t;
            }
        return any;
    }

    static bool childOccluded(const glint::ChildShape& c, const glint::Ray& ray, float tMin,
                              float tMax) {
        for (uint32_t p = 0; p < c.shape->primitiveCount(); ++p)
            if (c.shape->occluded(p, ray, tMin, tMax)) return true;
        return false;
    }

    bool subtracted(size_t i) const { return op_ == Operation::Difference && i > 0; }

    // The operation applied to the children's states, in(i) for child i.
    template <typename In>
    bool combine(In in) const {
        size_t n = children_.size();
        switch (op_) {
            case Operation::Union:
            case Operation::Merge:
                for (size_t i = 0; i < n; ++i)
                    if (in(i)) return true;
                return false;
            case Operation::Intersection:
                for (size_t i = 0; i < n; ++i)
                    if (!in(i)) return false;
                return true;
            case Operation::Difference:
                if (!in(0)) return false;
                for (size_t i = 1; i < n; ++i)
                    if (in(i)) return false;
                return true;
        }
        return false;
    }

    // A child whose crossings are exhausted keeps its state for the rest of the ray; some states
    // fix the result for good (outside the minuend, inside a subtrahend, outside one operand of
    // an intersection, inside one operand of a merge): nothing further can be hit.
    bool settled(SmallArray<Walk, 8>& w) const {
        bool allDone = true;
        for (size_t i = 0; i < children_.size(); ++i) {
            if (w[i].hasNext) {
                allDone = false;
                continue;
            }
            bool in = w[i].inside;
            switch (op_) {
                case Operation::Difference:
                    if (i == 0 ? !in : in) return true;
                    break;
                case Operation::Intersection:
                    if (!in) return true;
                    break;
                case Operation::Merge:
                case Operation::Union:
                    if (in) return true;
                    break;
            }
        }
        return allDone;
    }

    // The child's next crossing after tFrom, with its t error bound: the hit's error box (and the
    // rounding of the ray's origin into child space) seen along the ray, the larger of its
    // projection sum |e_i d_i| / |d|^2 and the shift of the crossing when the surface moves
    // across the box, plus gamma(3) |t| for the rounding of t to float, of the direction into
    // child space, and the double-precision solve (each at most about one eps |t|).
    void advance(const glint::ChildShape& c, Walk& w, float tFrom) const {
        w.hasNext =
            childIntersect(c, w.ray, tFrom, std::numeric_limits<float>::infinity(), &w.next);
        // A child breaking the strictly-increasing contract would stall the walk: treat it as
        // having no further crossings.
        if (w.hasNext && !(w.next.t > tFrom)) w.hasNext = false;
        if (!w.hasNext) return;
        w.nextLeaving = glint::dot(w.ray.d, w.next.ng) > 0;
        double num = 0, dd = 0, across = 0, nd = 0;
        for (int i = 0; i < 3; ++i) {
            double di = w.ray.d[i], ei = double(w.next.pError[i]) + double(w.oError[i]);
            num += ei * std::abs(di);
            dd += di * di;
            across += ei * std::abs(double(w.next.ng[i]));
            nd += di * double(w.next.ng[i]);
        }
        // The surface may lie anywhere in the box: moved across it by `across`, the crossing
        // moves along the ray by across / |n . d|, which grows without bound at grazing
        // incidence (two coincident spheres seen edge-on).
        double alongRay = dd > 0 ? num / dd : 0;
        if (nd != 0 && dd > 0) {
            // ... though a curved surface moved by `across` shifts a near-tangent crossing only
            // by about its sag, sqrt(2 r across), however small |n . d| gets.
            double grazing = across / std::abs(nd);
            double r = double(w.next.curvatureRadius);
            if (r < std::numeric_limits<double>::infinity())
                grazing = std::min(grazing, (std::sqrt(2 * r * across) + across) / std::sqrt(dd));
            alongRay = std::max(alongRay, grazing);
        }
        double e = alongRay + double(glint::gamma(3)) * std::abs(w.next.t);
        w.nextErrT = glint::nextFloatUp(float(e));
    }

    static bool stateWithoutCrossings(const glint::ChildShape& c, const Walk& w, float tMin) {
        if (c.shape->bounded()) return false;
        // Any point past tMin will do: the state is constant there. In double, so that it cannot
        // round back onto the surface at tMin.
        double t = double(tMin) + std::max(1.0, std::abs(double(tMin)));
        return c.shape->inside(Vec3d(w.ray.o) + Vec3d(w.ray.d) * t);
    }

    void initWalk(const glint::ChildShape& c, const glint::Ray& ray, Walk& w) const {
        w.ray = childRay(c, ray);
        w.oError = {0, 0, 0};
        if (!c.identity) c.childFromParent.point(ray.o, Vec3f{0, 0, 0}, &w.oError);
    }

    // Maps a child's hit into the CSG's space; a subtracted child's surface bounds the result
    // from the other side, so its normals turn round to point out of the result.
    void report(size_t i, const glint::ShapeHit& childHit, glint::ShapeHit* hit) const {
        const glint::ChildShape& c = children_[i];
        *hit = childHit;
        if (!c.identity) {
            hit->p = c.parentFromChild.point(childHit.p, childHit.pError, &hit->pError);
            hit->ng = glint::normalize(c.parentFromChild.normal(childHit.ng));
            hit->ns = glint::normalize(c.parentFromChild.normal(childHit.ns));
            hit->curvatureRadius = childHit.curvatureRadius * curvatureScale_[i];
        }
        if (subtracted(i)) {
            hit->ng = -hit->ng;
            hit->ns = -hit->ns;
        }
    }

    bool intersectUnion(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        size_t best = 0;
        glint::ShapeHit h, bestHit;
        bool any = false;
        for (size_t i = 0; i < children_.size(); ++i)
            if (childIntersect(children_[i], childRay(children_[i], ray), tMin, tMax, &h)) {
                any = true;
                tMax = h.t;
                bestHit = h;
                best = i;
            }
        if (any) report(best, bestHit, hit);
        return any;
    }

    // Where a walk stopped: a caller stepping tMin from hit to hit along one ray (a parent CSG,
    // transmissive shadows) resumes it instead of restarting it, which for nested CSG would walk
    // every operand again for every crossing of its parent: exponential in the depth. One slot
    // per CSG node per thread, a few dozen nodes deep.
    struct Resume {
        uint64_t owner = 0;  // the node's id: unlike its address, never reused by a later node
        glint::Ray ray;
        float t = 0;  // the t last reported: a call with tMin == t resumes
        bool result = false;
        std::vector<Walk> walks;
    };
    Resume* resumeSlot(bool create) const {
        thread_local Resume slots[64];
        thread_local unsigned next = 0;
        for (Resume& r : slots)
            if (r.owner == id_) return &r;
        if (!create) return nullptr;
        Resume& r = slots[next++ % 64];
        r.owner = id_;
        r.walks.clear();
        return &r;
    }

    // Each child's state at tMin and its first crossing after it; false when the result is
    // empty (or fixed) from tMin on.
    bool startWalk(const glint::Ray& ray, float tMin, float tMax, SmallArray<Walk, 8>& w,
                   bool* result) const {
        const size_t n = children_.size();
        // The state before a child's first crossing after tMin is what that crossing leaves.
        // Without one, a bounded solid is outside (no ray ends inside it), and an unbounded one
        // (a half-space the ray runs parallel to or has already crossed) is classified at a
        // point well past tMin: tMin itself may be on its surface (the previous hit, or a
        // spawned ray's origin), where inside() is a coin toss.
        for (size_t i = 0; i < n; ++i) {
            const glint::ChildShape& c = children_[i];
            initWalk(c, ray, w[i]);
            advance(c, w[i], tMin);
            w[i].inside = w[i].hasNext ? w[i].nextLeaving : stateWithoutCrossings(c, w[i], tMin);
            // Outside the minuend (or one operand of an intersection) until tMax or for good: the
            // result is empty there, and the remaining children need not be walked at all (the
            // common case of a ray that misses, and of Embree narrowing tMax).
            bool decisive =
                op_ == Operation::Intersection || (op_ == Operation::Difference && i == 0);
            if (decisive && !w[i].inside && !(w[i].hasNext && w[i].next.t < tMax)) return false;
        }
        if (settled(w)) return false;

        *result = combine([&](size_t i) { return w[i].inside; });
        return true;
    }

    bool intersectRobust(const glint::Ray& ray, float tMin, float tMax,
                         glint::ShapeHit* hit) const {
        const size_t n = children_.size();
        SmallArray<Walk, 8> w(n);
        Resume* resume = resumeSlot(false);
        bool resumed = resume && resume->walks.size() == n && resume->t == tMin &&
                       resume->ray.o == ray.o && resume->ray.d == ray.d;
        if (resume) resume->walks.clear();  // used up, or stale
        bool result = false;
        if (resumed) {
            for (size_t i = 0; i < n; ++i) w[i] = resume->walks[i];
            result = resume->result;
        } else if (!startWalk(ray, tMin, tMax, w, &result)) {
            return false;
        }
        for (;;) {
            // The earliest pending crossing opens a group.
            size_t k = n;
            for (size_t i = 0; i < n; ++i)
                if (w[i].hasNext && (k == n || w[i].next.t < w[k].next.t)) k = i;
            if (k == n || !(w[k].next.t < tMax)) return false;
            float lo = w[k].next.t - w[k].nextErrT, hi = w[k].next.t + w[k].nextErrT;
            Candidate entering, leaving;
            for (;;) {
                Walk& wk = w[k];
                // Record the crossing as the hit to report if the group turns out to enter (or
                // leave) the result: its normal, as the result sees it, must agree.
                bool outward = wk.nextLeaving != subtracted(k);
                Candidate& cand = outward ? leaving : entering;
                if (!cand.valid && wk.next.t < tMax) cand = {true, k, wk.next};
                bool wasLeaving = wk.nextLeaving;
                advance(children_[k], wk, wk.next.t);
                // Bounded solids are outside beyond their last crossing, whatever a grazing
                // (near-tangent) last crossing's normal says.
                wk.inside = wk.hasNext ? wk.nextLeaving
                                       : (children_[k].shape->bounded() ? false : !wasLeaving);
                // The next member: any pending crossing whose error interval reaches the group's.
                k = n;
                for (size_t i = 0; i < n; ++i)
                    if (w[i].hasNext && w[i].next.t - w[i].nextErrT <= hi &&
                        (k == n || w[i].next.t < w[k].next.t))
                        k = i;
                if (k == n) break;
                lo = std::min(lo, w[k].next.t - w[k].nextErrT);
                hi = std::max(hi, w[k].next.t + w[k].nextErrT);
            }
            bool after = combine([&](size_t i) { return w[i].inside; });
            // A group whose error interval reaches back to tMin is the surface the ray starts on
            // (a spawned ray), or the rest of a group a previous call reported at tMin: it sets
            // the state but is no new crossing.
            if (after != result && lo > tMin) {
                const Candidate& cand = after ? entering : leaving;
                if (!cand.valid) return false;  // only crossings at or beyond tMax agree
                report(cand.child, cand.hit, hit);
                // A caller stepping tMin to this hit resumes past the whole group, which a
                // restart could not reassemble from the members after tMin alone; a restart
                // (another ray in between evicted the slot) still starts past the members
                // before the hit.
                Resume* slot = resumeSlot(true);
                slot->ray = ray;
                slot->t = hit->t;
                slot->result = after;
                slot->walks.assign(&w[0], &w[0] + n);
                return true;
            }
            result = after;
            if (settled(w)) return false;
        }
    }

    // The textbook classification (Roth 1982): each child's state at the ray origin from
    // inside(origin), toggled at each of its crossings in t order, one crossing at a time. A
    // ray starting on a surface (every spawned ray) or coincident faces break it.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        const size_t n = children_.size();
        SmallArray<Walk, 8> w(n);
        float tStart = std::min(tMin, 0.f);
        for (size_t i = 0; i < n; ++i) {
            const glint::ChildShape& c = children_[i];
            initWalk(c, ray, w[i]);
            w[i].inside = c.shape->inside(Vec3d(w[i].ray.o));
            w[i].hasNext = childIntersect(c, w[i].ray, tStart,
                                          std::numeric_limits<float>::infinity(), &w[i].next);
        }
        bool result = combine([&](size_t i) { return w[i].inside; });
        for (;;) {
            size_t k = n;
            for (size_t i = 0; i < n; ++i)
                if (w[i].hasNext && (k == n || w[i].next.t < w[k].next.t)) k = i;
            if (k == n || !(w[k].next.t < tMax)) return false;
            Walk& wk = w[k];
            wk.inside = !wk.inside;
            bool after = combine([&](size_t i) { return w[i].inside; });
            if (after != result && wk.next.t > tMin) {
                report(k, wk.next, hit);
                return true;
            }
            result = after;
            wk.hasNext = childIntersect(children_[k], wk.ray, wk.next.t,
                                        std::numeric_limits<float>::infinity(), &wk.next);
        }
    }

    Operation op_;
    glint::IntersectMethod method_;
    std::vector<glint::ChildShape> children_;
    std::vector<float> curvatureScale_;  // of each child's placement, for curvatureRadius
    uint64_t id_ = nextId();             // keys this node's resume slots

    static uint64_t nextId() {
        static std::atomic<uint64_t> counter{0};
        return ++counter;
    }
};

/// The schema every CSG type shares.
inline constexpr glint::ParamSpec kParams[] = {
    {"children", glint::ParamType::ShapeArray, nullptr,
     "the operand shapes: nested shape objects {\"type\": ..., \"transform\": ..., ...}"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" (grouped coincident crossings) or \"naive\" (textbook classification)"},
};

}  // namespace glint_csg
