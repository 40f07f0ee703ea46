// SPDX-License-Identifier: Apache-2.0
// Constructive solid geometry: the shape behind the union, intersection, difference and merge
// plugins (POV-Ray's four CSG objects). A CSG tree is one Shape with one primitive: Embree sees a
// single user geometry bounded by the tree's bounds, and intersect() classifies the ray against
// the operands itself, by the walk of csg_walk.h ("robust", resumed through csg_resume.h) or by
// the textbook classification of csg_naive.h ("naive"). A union classifies nothing: it reports
// the closest surface of any operand. An intersection of half-spaces alone (a polytope) is
// clipped against its faces in one pass first (csg_polytope.h), the walk deciding only the rays
// too close to call.
#pragma once

#include <glint/glint.h>

#include "csg_naive.h"
#include "csg_operands.h"
#include "csg_polytope.h"
#include "csg_resume.h"
#include "csg_walk.h"
#include "halfspace_bounds.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace glint::shapes {

class Csg final : public glint::Shape {
  public:
    Csg(Operation op, glint::IntersectMethod method, std::vector<Operand> operands)
        : rule_(op, operands.size()), method_(method), operands_(std::move(operands)) {
        if (op == Operation::Intersection) boundHalfSpaces();
        if (polytope_ && method_ == glint::IntersectMethod::Robust)
            faces_ = polytopeFaces(operands_);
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
        std::vector<Operand> operands;
        operands.reserve(children.size());
        for (glint::ChildShape& c : children)
            operands.push_back({std::move(c.shape), glint::Placement(c.parentFromChild)});
        return new Csg(op, method, std::move(operands));
    }

    // A union reports every surface of its operands, interior ones included, so a CSG walking
    // its crossings would misread inside and outside: as an operand it must be a merge.
    bool isSolid() const override { return rule_.operation() != Operation::Union; }

    bool inside(const glint::Vec3d& p) const override {
        SmallArray<bool, 16> in(operands_.size());
        for (size_t i = 0; i < operands_.size(); ++i) {
            const Operand& op = operands_[i];
            in[i] = op.shape->inside(op.placement.toChild(p));
        }
        return rule_.combine([&](size_t i) { return in[i]; });
    }

    // Operands count as their own types (an implicit surface in a difference is an implicit).
    void reportCounters(glint::CounterSink& sink) const override {
        for (const Operand& op : operands_) op.shape->reportCounters(sink);
    }

    bool bounded() const override {
        switch (rule_.operation()) {
            case Operation::Union:
            case Operation::Merge:
                for (const Operand& op : operands_)
                    if (!op.shape->bounded()) return false;
                return true;
            case Operation::Intersection:
                if (polytope_) return true;
                for (const Operand& op : operands_)
                    if (op.shape->bounded()) return true;
                return false;
            case Operation::Difference:
                return operands_[0].shape->bounded();
        }
        return true;
    }

    glint::Bounds3f bounds(uint32_t) const override {
        Operation operation = rule_.operation();
        if (operation == Operation::Difference) return operands_[0].bounds();
        if (operation != Operation::Intersection) {
            glint::Bounds3f b;
            for (const Operand& op : operands_) b.extend(op.bounds());
            return b;
        }
        glint::Bounds3f b = polytopeBox_;
        bool any = polytope_;
        for (const Operand& op : operands_) {
            if (!op.shape->bounded()) continue;
            glint::Bounds3f ob = op.bounds();
            if (!any) {
                b = ob;
                any = true;
                continue;
            }
            b.lower = glint::max(b.lower, ob.lower);
            b.upper = glint::min(b.upper, ob.upper);
        }
        // Disjoint operands: the intersection is empty and can never be hit, but the host wants
        // a real box; a point there costs nothing.
        if (b.empty()) b.upper = b.lower = glint::min(b.lower, b.upper);
        return b;
    }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (rule_.operation() == Operation::Union) return intersectUnion(ray, tMin, tMax, hit);
        size_t operand = 0;
        glint::ShapeHit operandHit;
        if (method_ == glint::IntersectMethod::Naive) {
            if (!naiveResultCrossing(rule_, operands_, ray, tMin, tMax, &operand, &operandHit))
                return false;
            report(operand, operandHit, hit);
            return true;
        }
        if (!faces_.empty()) {
            size_t face = 0;
            switch (clipToPolytope(faces_, ray, tMin, tMax, &face)) {
                case PolytopeAnswer::Miss:
                    return false;
                case PolytopeAnswer::Hit:
                    if (reportFace(face, ray, tMin, tMax, hit)) return true;
                    break;
                case PolytopeAnswer::Undecided:
                    break;
            }
        }
        return intersectRobust(ray, tMin, tMax, hit);
    }

    bool occluded(uint32_t prim, const glint::Ray& ray, float tMin, float tMax) const override {
        if (rule_.operation() == Operation::Union) {
            for (const Operand& op : operands_)
                if (op.occluded(op.placement.toChild(ray), tMin, tMax)) return true;
            return false;
        }
        if (!faces_.empty()) {
            size_t face = 0;
            switch (clipToPolytope(faces_, ray, tMin, tMax, &face)) {
                case PolytopeAnswer::Miss:
                    return false;
                case PolytopeAnswer::Hit:
                    return true;
                case PolytopeAnswer::Undecided:
                    break;
            }
        }
        glint::ShapeHit hit;
        return intersect(prim, ray, tMin, tMax, &hit);
    }

  private:
    // The hit on the polytope's face `face` that clipToPolytope found, as the walk would report
    // it: the operand's own intersection in its space. False (the walk decides) should that
    // disagree with the slabs, in range or in direction.
    bool reportFace(size_t face, const glint::Ray& ray, float tMin, float tMax,
                    glint::ShapeHit* hit) const {
        const Operand& op = operands_[face];
        const glint::Ray child = op.placement.toChild(ray);
        glint::ShapeHit h;
        if (!op.intersect(child, tMin, tMax, &h)) return false;
        const bool leaving = glint::dot(glint::Vec3d(ray.d), faces_[face].n) > 0;
        if ((glint::dot(child.d, h.ng) > 0) != leaving) return false;
        report(face, h, hit);
        return true;
    }

    // The polytope the half-space operands enclose (POV-Ray's polyhedra are intersections of
    // planes), each carried into the node's space: dot(n, C p + t) < d is dot(C^T n, p) <
    // d - dot(n, t) for the operand's childFromParent C p + t.
    void boundHalfSpaces() {
        std::vector<HalfSpace> halfSpaces;
        for (const Operand& op : operands_) {
            glint::Vec3d n;
            double d;
            if (!op.shape->halfSpace(&n, &d)) continue;
            const auto& m = op.placement.childFromParent().matrix().m;
            glint::Vec3d nParent{m[0][0] * n.x + m[1][0] * n.y + m[2][0] * n.z,
                                 m[0][1] * n.x + m[1][1] * n.y + m[2][1] * n.z,
                                 m[0][2] * n.x + m[1][2] * n.y + m[2][2] * n.z};
            halfSpaces.push_back({nParent, d - (n.x * m[0][3] + n.y * m[1][3] + n.z * m[2][3])});
        }
        glint::Vec3d lo, hi;
        if (!polytopeBounds(halfSpaces, &lo, &hi)) return;
        for (int k = 0; k < 3; ++k) {
            polytopeBox_.lower[k] = glint::nextFloatDown(float(lo[k]));
            polytopeBox_.upper[k] = glint::nextFloatUp(float(hi[k]));
        }
        polytope_ = true;
    }

    // Maps an operand's hit into the CSG's space; a subtracted operand's normals turn round to
    // point out of the result.
    void report(size_t i, const glint::ShapeHit& operandHit, glint::ShapeHit* hit) const {
        *hit = operands_[i].placement.toParent(operandHit);
        if (rule_.subtracted(i)) {
            hit->ng = -hit->ng;
            hit->ns = -hit->ns;
        }
    }

    bool intersectUnion(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        size_t best = 0;
        glint::ShapeHit h, bestHit;
        bool any = false;
        for (size_t i = 0; i < operands_.size(); ++i) {
            const Operand& op = operands_[i];
            if (op.intersect(op.placement.toChild(ray), tMin, tMax, &h)) {
                any = true;
                tMax = h.t;
                bestHit = h;
                best = i;
            }
        }
        if (any) report(best, bestHit, hit);
        return any;
    }

    bool intersectRobust(const glint::Ray& ray, float tMin, float tMax,
                         glint::ShapeHit* hit) const {
        const size_t n = operands_.size();
        OperandWalks w(n);
        bool result = false;
        ResumeCache& cache = ResumeCache::thisThread();
        if (!cache.take(id_, ray, tMin, n, w, &result) &&
            !startWalk(rule_, operands_, ray, tMin, tMax, w, &result))
            return false;
        size_t operand = 0;
        glint::ShapeHit operandHit;
        if (!nextResultCrossing(rule_, operands_, tMin, tMax, w, &result, &operand, &operandHit))
            return false;
        report(operand, operandHit, hit);
        // A caller stepping tMin to this hit resumes past the whole group it belongs to.
        cache.store(id_, ray, hit->t, result, w, n);
        return true;
    }

    static uint64_t nextId() {
        static std::atomic<uint64_t> counter{0};
        return ++counter;
    }

    Rule rule_;
    glint::IntersectMethod method_;
    std::vector<Operand> operands_;
    bool polytope_ = false;  // the half-space operands enclose a bounded polytope
    glint::Bounds3f polytopeBox_;
    std::vector<PolytopeFace> faces_;  // the faces, when every operand is a half-space
    uint64_t id_ = nextId();           // keys this node's slots in the threads' ResumeCache
};

/// The schema every CSG type shares.
inline constexpr glint::ParamSpec kCsgParams[] = {
    {"children", glint::ParamType::ShapeArray, nullptr,
     "the operand shapes: nested shape objects {\"type\": ..., \"transform\": ..., ...}"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" (grouped coincident crossings) or \"naive\" (textbook classification)"},
};

}  // namespace glint::shapes
