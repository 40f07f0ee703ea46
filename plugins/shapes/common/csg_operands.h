// SPDX-License-Identifier: Apache-2.0
// What every CSG method works on: the operation, the rule by which the operands' inside/outside
// states combine under it, and the operands, each a shape placed in the CSG node's space.
#pragma once

#include <glint/glint.h>

#include <cstddef>
#include <cstdint>
#include <memory>

namespace glint::shapes {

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

/// A few elements on the stack, the rest on the heap: one per operand, per ray.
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

/// One operand: a shape and its placement in the CSG node's space.
struct Operand {
    std::shared_ptr<glint::Shape> shape;
    glint::Placement placement;

    /// Closest crossing of any of the shape's primitives; the ray is in the operand's space.
    bool intersect(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        bool any = false;
        for (uint32_t p = 0; p < shape->primitiveCount(); ++p)
            if (shape->intersect(p, ray, tMin, tMax, hit)) {
                any = true;
                tMax = hit->t;
            }
        return any;
    }
    bool occluded(const glint::Ray& ray, float tMin, float tMax) const {
        for (uint32_t p = 0; p < shape->primitiveCount(); ++p)
            if (shape->occluded(p, ray, tMin, tMax)) return true;
        return false;
    }
    /// Bounds of all its primitives in the node's space.
    glint::Bounds3f bounds() const {
        glint::Bounds3f b;
        for (uint32_t p = 0; p < shape->primitiveCount(); ++p) b.extend(shape->bounds(p));
        return placement.toParent(b);
    }
};

/// How a node's result (inside or outside) follows from its operands' states.
class Rule {
  public:
    Rule(Operation op, size_t operands) : op_(op), operands_(operands) {}

    Operation operation() const { return op_; }

    /// A subtracted operand's surface bounds the result from the other side: its normals turn
    /// round to point out of the result.
    bool subtracted(size_t i) const { return op_ == Operation::Difference && i > 0; }

    /// The result lies within operand i (any operand of an intersection, a difference's first):
    /// outside it the result is empty.
    bool containsResult(size_t i) const {
        return op_ == Operation::Intersection || (op_ == Operation::Difference && i == 0);
    }

    /// The operation applied to the operands' states, in(i) for operand i.
    template <typename In>
    bool combine(In in) const {
        size_t n = operands_;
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

    /// Whether operand i keeping `inside` for the rest of the ray fixes the result for good:
    /// outside the minuend, inside a subtrahend, outside one operand of an intersection, inside
    /// one operand of a merge (or union).
    bool fixesResult(size_t i, bool inside) const {
        switch (op_) {
            case Operation::Difference:
                return i == 0 ? !inside : inside;
            case Operation::Intersection:
                return !inside;
            case Operation::Merge:
            case Operation::Union:
                return inside;
        }
        return false;
    }

  private:
    Operation op_;
    size_t operands_;
};

}  // namespace glint::shapes
