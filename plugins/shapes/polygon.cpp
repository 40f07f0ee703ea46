// SPDX-License-Identifier: Apache-2.0
/**
 * polygon — planar polygon, concave or with holes, by the even-odd rule.
 *
 * | parameter  | type   | default  | meaning                                                 |
 * |------------|--------|----------|---------------------------------------------------------|
 * | points     | vec3[] | required | vertices, loop after loop                               |
 * | loop_sizes | int[]  | []       | number of points in each loop (>= 3 each); [] = one loop |
 * | method     | string | "robust" | "robust" or "naive" (textbook float intersection)       |
 *
 * The points are split into consecutive loops of `loop_sizes` points (all of them one loop when
 * it is empty): an outer boundary and holes, or any loops at all, combined by the even-odd rule
 * (a point is on the polygon when a ray from it in the plane crosses the loops an odd number of
 * times). Loops may be concave and may intersect themselves and each other: the centre of a
 * pentagram is outside it.
 *
 * The intersector is the classic one: cross the supporting plane, then test the hit point
 * against the loops in 2D after dropping the coordinate in which the plane's normal is largest
 * (the projection that distorts the polygon least), counting edge crossings. The normal is
 * computed by Newell's method from the first loop, in double; the first loop is
 * counter-clockwise seen from the side the normal points to, and the geometric normal is that
 * normal whichever side a ray comes from. The plane passes through the centroid of the points.
 *
 * The points must be coplanar to within what rounding coplanar points to float can cause: each
 * point moves by at most delta = sqrt(3) u max|coordinate| (u = 2^-24), which moves it off the
 * true plane by up to 2 delta once the centroid's motion is counted, and tilts the Newell normal
 * by up to P delta / A (P the first loop's perimeter, A its area), which moves a point at
 * distance L from the centroid by up to L P delta / A. Points further from the fitted plane than
 * twice the sum of these are rejected. So is a first loop whose area is no larger than P delta,
 * what the rounding alone could produce: its normal would be noise.
 *
 * uv: the hit point's coordinates along an orthonormal frame of the plane whose first axis
 * follows the first edge, normalised by the points' bounding rectangle in that frame.
 *
 * Emission: a polygon of one loop of four points that form a parallelogram (the fourth point
 * where the other three put it, to within the rounding of the points: 4 delta) is an area light
 * when its material emits. A rectangle among them (its sides square to within 2 delta times
 * their summed lengths) is sampled uniformly in the solid angle it subtends, by Urena, Fajardo and
 * King's spherical rectangle (common/spherical_rectangle.h), which leaves only the cosine at the
 * lit point to the noise; where it subtends less than about 1.9e-7 sr, and that parametrisation
 * is coarser than float (SphericalRectangle::exact), and for other parallelograms, it is sampled
 * uniformly by area. Other polygons are lit by BSDF sampling alone. The rectangle is expressed
 * as this polygon rather than a shape of its own, whose intersector would repeat this one.
 *
 * "robust": plane crossing in double, the hit point projected onto the plane, and a crossing
 * test in double that treats every edge the same whatever the polygon or the direction it is
 * walked in (endpoints ordered by their 2D y, half-open in y), so that two polygons sharing an
 * edge or a vertex count a ray through it exactly once. "naive": the same in float with
 * p = o + t d and the textbook crossing test (PNPOLY). Rays in the plane miss.
 */
#include <glint/glint.h>

#include "common/spherical_rectangle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

using glint::Vec3d;
using glint::Vec3f;

struct Point2 {
    double x, y;
};

// An edge in the 2D projection with its endpoints ordered by y (y0 < y1): the crossing test then
// evaluates it bit for bit alike in every polygon that has it, whichever way they walk it.
struct Edge2 {
    double x0, y0, x1, y1;
};

struct Point2f {
    float x, y;
};

class Polygon final : public glint::Shape {
  public:
    struct Geometry {
        Vec3d n;
        double offset = 0;
        int dropAxis = 2;
        std::vector<Edge2> edges;
        std::vector<std::vector<Point2f>> loops;  // for the naive test, as walked
        Vec3d s, t;                               // uv frame
        double uMin = 0, uScale = 1, vMin = 0, vScale = 1;
        glint::Bounds3f bounds;
        /// For a parallelogram, what it emits from: corner + a ex + b ey, a and b in [0, 1], in
        /// the plane; ex and ey square for a rectangle.
        struct Emitter {
            Vec3d corner, ex, ey;
            bool rectangle = false;
            double area = 0;
        };
        std::optional<Emitter> emitter;
    };

    Polygon(Geometry g, glint::IntersectMethod method)
        : g_(std::move(g)), nf_(g_.n), offsetf_(float(g_.offset)), method_(method) {}

    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        std::vector<Vec3f> points = params.getVec3s("points");
        std::vector<int> sizes = params.getInts("loop_sizes");
        glint::IntersectMethod method = params.getMethod();

        if (sizes.empty()) {
            if (points.size() < 3)
                params.error("points", "a polygon needs at least 3 points, got " +
                                           std::to_string(points.size()));
            sizes.push_back(int(points.size()));
        }
        int64_t total = 0;
        for (size_t i = 0; i < sizes.size(); ++i) {
            if (sizes[i] < 3)
                params.error("loop_sizes", "loop " + std::to_string(i) + " has " +
                                               std::to_string(sizes[i]) +
                                               " points; every loop needs at least 3");
            total += sizes[i];
        }
        if (total != int64_t(points.size()))
            params.error("loop_sizes", "the loop sizes add up to " + std::to_string(total) +
                                           " points, but there are " +
                                           std::to_string(points.size()));

        Geometry g;
        // Newell's method on the first loop, relative to its first point (which keeps the
        // products at the polygon's own scale for polygons far from the origin).
        const int first = sizes[0];
        Vec3d v0(points[0]);
        Vec3d newell;
        double perimeter = 0;
        for (int i = 0; i < first; ++i) {
            Vec3d a = Vec3d(points[size_t(i)]) - v0,
                  b = Vec3d(points[size_t((i + 1) % first)]) - v0;
            newell.x += (a.y - b.y) * (a.z + b.z);
            newell.y += (a.z - b.z) * (a.x + b.x);
            newell.z += (a.x - b.x) * (a.y + b.y);
            perimeter += glint::length(b - a);
        }
        double area = 0.5 * glint::length(newell);
        double maxCoord = 0;
        for (const Vec3f& p : points)
            maxCoord = std::max(maxCoord, double(glint::maxComponent(glint::abs(p))));
        // How far rounding to float may have moved each point (see the doc block).
        double delta = std::sqrt(3.0) * double(glint::kMachineEpsilon) * maxCoord;
        if (!(area > perimeter * delta))
            params.error("points",
                         "the first loop is degenerate (its points are collinear or repeated), "
                         "so it has no normal");
        g.n = newell / glint::length(newell);

        Vec3d centroid;
        for (const Vec3f& p : points) centroid += Vec3d(p);
        centroid = centroid / double(points.size());
        g.offset = glint::dot(g.n, centroid);
        double reach = 0;
        for (const Vec3f& p : points) reach = std::max(reach, glint::length(Vec3d(p) - centroid));
        double tolerance = 2 * delta * (2 + reach * perimeter / area);
        for (size_t i = 0; i < points.size(); ++i) {
            double dev = std::abs(glint::dot(g.n, Vec3d(points[i])) - g.offset);
            if (dev > tolerance) {
                char buf[160];
                std::snprintf(buf, sizeof buf,
                              "the points are not coplanar: point %zu is %.3g from the plane of "
                              "the polygon (the tolerance for float rounding is %.3g)",
                              i, dev, tolerance);
                params.error("points", buf);
            }
        }

        if (sizes.size() == 1 && points.size() == 4) g.emitter = parallelogram(g, points, delta);

        Vec3d an = glint::abs(g.n);
        g.dropAxis = an.x > an.y ? (an.x > an.z ? 0 : 2) : (an.y > an.z ? 1 : 2);
        const int ax = (g.dropAxis + 1) % 3, ay = (g.dropAxis + 2) % 3;
        size_t start = 0;
        for (int size : sizes) {
            std::vector<Point2f> loop;
            for (int i = 0; i < size; ++i) {
                const Vec3f& a = points[start + size_t(i)];
                const Vec3f& b = points[start + size_t((i + 1) % size)];
                loop.push_back({a[ax], a[ay]});
                // Horizontal edges are never crossed under the half-open rule: drop them.
                if (a[ay] == b[ay]) continue;
                bool up = a[ay] < b[ay];
                const Vec3f& lo = up ? a : b;
                const Vec3f& hi = up ? b : a;
                g.edges.push_back({lo[ax], lo[ay], hi[ax], hi[ay]});
            }
            g.loops.push_back(std::move(loop));
            start += size_t(size);
        }

        // uv frame: the first edge (or the first one not along the normal) projected into the
        // plane, and the normal crossed with it.
        g.s = {};
        for (int i = 0; i < first && glint::length(g.s) == 0; ++i) {
            Vec3d e = Vec3d(points[size_t((i + 1) % first)]) - Vec3d(points[size_t(i)]);
            e = e - g.n * glint::dot(g.n, e);
            if (glint::length(e) > 0) g.s = glint::normalize(e);
        }
        g.t = glint::cross(g.n, g.s);
        double uMin = INFINITY, uMax = -INFINITY, vMin = INFINITY, vMax = -INFINITY;
        for (const Vec3f& p : points) {
            double u = glint::dot(g.s, Vec3d(p)), v = glint::dot(g.t, Vec3d(p));
            uMin = std::min(uMin, u);
            uMax = std::max(uMax, u);
            vMin = std::min(vMin, v);
            vMax = std::max(vMax, v);
        }
        // The area is positive, so both extents are.
        g.uMin = uMin;
        g.uScale = 1 / (uMax - uMin);
        g.vMin = vMin;
        g.vScale = 1 / (vMax - vMin);

        // A hit lies on the plane over a 2D point inside the loops' projection: a convex
        // combination of the points moved along the dropped axis onto the plane (they are up to
        // the coplanarity tolerance off it). Pad by the hit points' error bound: gamma(1) of
        // their magnitude, which gamma(4) of the magnitude covers twice over with the rounding
        // of the moved points and of the box, plus the double residual of the projection,
        // gamma(12) of about sum |q_i| + |offset| + |s| (see intersect) with |s| double rounding
        // noise of the ray: gamma(2) of the largest magnitude holds it for any ray within 2^50
        // times that of the polygon, and keeps the box of an axis-aligned polygon from being
        // flat.
        const int k = g.dropAxis;
        std::vector<Vec3d> moved;
        double scale = std::abs(g.offset);
        for (const Vec3f& p : points) {
            Vec3d q(p);
            q[k] += (g.offset - glint::dot(g.n, q)) / g.n[k];
            moved.push_back(q);
            scale = std::max(scale, glint::maxComponent(glint::abs(q)));
        }
        for (const Vec3d& q : moved)
            for (int i = 0; i < 3; ++i) {
                double pad =
                    double(glint::gamma(4)) * std::abs(q[i]) + double(glint::gamma(2)) * scale;
                g.bounds.lower[i] =
                    std::min(g.bounds.lower[i], glint::nextFloatDown(float(q[i] - pad)));
                g.bounds.upper[i] =
                    std::max(g.bounds.upper[i], glint::nextFloatUp(float(q[i] + pad)));
            }
        return new Polygon(std::move(g), method);
    }

    glint::Bounds3f bounds(uint32_t) const override { return g_.bounds; }

    bool intersect(uint32_t, const glint::Ray& ray, float tMin, float tMax,
                   glint::ShapeHit* hit) const override {
        if (method_ == glint::IntersectMethod::Naive) return intersectNaive(ray, tMin, tMax, hit);
        double t, s;
        Vec3d p;
        if (!solve(ray, tMin, tMax, &t, &p, &s)) return false;
        Vec3d q = p + g_.n * s;
        hit->t = float(t);
        hit->p = Vec3f(p);
        hit->pError =
            glint::planarHitError(g_.n, g_.offset, Vec3d(ray.o), Vec3d(ray.d), t, q, s, hit->p);
        hit->ng = hit->ns = nf_;
        hit->uv = uv(glint::dot(g_.s, p), glint::dot(g_.t, p));
        return true;
    }

    bool occluded(uint32_t, const glint::Ray& ray, float tMin, float tMax) const override {
        if (method_ == glint::IntersectMethod::Naive) {
            glint::ShapeHit hit;
            return intersectNaive(ray, tMin, tMax, &hit);
        }
        double t, s;
        Vec3d p;
        return solve(ray, tMin, tMax, &t, &p, &s);
    }

    // Area-light sampling of a parallelogram (see the doc block): the spherical rectangle where
    // it is exact, else by area.
    bool sampleFrom(const Vec3f& ref, glint::Vec2f u, glint::ShapeSample* s) const override {
        if (!g_.emitter) return false;
        const Geometry::Emitter& e = *g_.emitter;
        Vec3d r(ref);
        double a = u.x, b = u.y;
        std::optional<glint::shapes::SphericalRectangle> sr = sphericalRectangle(r);
        if (sr) {
            // Back to the rectangle's parameters, so that the point lies on the rectangle to the
            // rounding of the sum below whichever way it was found.
            Vec3d q = sr->sample(u) - e.corner;
            a = std::clamp(glint::dot(q, e.ex) / glint::dot(e.ex, e.ex), 0.0, 1.0);
            b = std::clamp(glint::dot(q, e.ey) / glint::dot(e.ey, e.ey), 0.0, 1.0);
        }
        Vec3d p = e.corner + e.ex * a + e.ey * b;
        s->p = Vec3f(p);
        // A few double roundings of |corner| + |ex| + |ey|, then one float rounding.
        Vec3f err =
            glint::abs(s->p) * glint::gamma(1) +
            Vec3f((glint::abs(e.corner) + glint::abs(e.ex) + glint::abs(e.ey)) * glint::gammaD(8));
        s->pError = {glint::nextFloatUp(err.x), glint::nextFloatUp(err.y),
                     glint::nextFloatUp(err.z)};
        s->n = nf_;
        s->pdf = sr ? float(1 / sr->solidAngle()) : areaPdf(r, Vec3d(s->p));
        return std::isfinite(s->pdf) && s->pdf > 0;
    }
    float pdfFrom(const Vec3f& ref, const Vec3f& onSurface, const Vec3f&) const override {
        if (!g_.emitter) return 0;
        std::optional<glint::shapes::SphericalRectangle> sr = sphericalRectangle(Vec3d(ref));
        float pdf = sr ? float(1 / sr->solidAngle()) : areaPdf(Vec3d(ref), Vec3d(onSurface));
        return std::isfinite(pdf) ? pdf : 0;
    }
    float area() const override { return g_.emitter ? float(g_.emitter->area) : 0; }

  private:
    // The four points as a parallelogram in the polygon's plane, when they are one to within
    // their rounding to float (each moved by up to delta): the fourth point 4 delta from where
    // the others put it, and for a rectangle the sides' dot product within what moving each end
    // by delta does to it. Double rounding of the projection is far below delta.
    static std::optional<Geometry::Emitter> parallelogram(const Geometry& g,
                                                          const std::vector<Vec3f>& points,
                                                          double delta) {
        Vec3d q[4];
        for (int i = 0; i < 4; ++i) {
            Vec3d p(points[size_t(i)]);
            q[i] = p - g.n * (glint::dot(g.n, p) - g.offset);
        }
        Vec3d ex = q[1] - q[0], ey = q[3] - q[0];
        if (glint::length(q[0] + q[2] - q[1] - q[3]) > 4 * delta) return std::nullopt;
        Geometry::Emitter e;
        e.corner = q[0];
        double lx = glint::length(ex), ly = glint::length(ey);
        e.rectangle = std::abs(glint::dot(ex, ey)) <= 2 * delta * (lx + ly + 2 * delta);
        // A rectangle's second side made square to the first: its points move by no more than
        // their rounding allowed.
        if (e.rectangle) ey = ey - ex * (glint::dot(ex, ey) / glint::dot(ex, ex));
        e.ex = ex;
        e.ey = ey;
        e.area = glint::length(glint::cross(ex, ey));
        return e;
    }

    // The spherical rectangle a rectangle subtends at `ref`, where its sampling is exact.
    std::optional<glint::shapes::SphericalRectangle> sphericalRectangle(const Vec3d& ref) const {
        const Geometry::Emitter& e = *g_.emitter;
        if (!e.rectangle) return std::nullopt;
        auto sr = glint::shapes::SphericalRectangle::seenFrom(ref, e.corner, e.ex, e.ey);
        if (sr && !sr->exact()) return std::nullopt;
        return sr;
    }

    // Uniform by area: the density per unit solid angle at `p` on the parallelogram.
    float areaPdf(const Vec3d& ref, const Vec3d& p) const {
        Vec3d wi = p - ref;
        double dist2 = glint::dot(wi, wi);
        double cos = std::abs(glint::dot(g_.n, wi)) / std::sqrt(dist2);
        if (!(dist2 > 0) || !(cos > 0)) return 0;
        float pdf = float(dist2 / (cos * g_.emitter->area));
        return std::isfinite(pdf) ? pdf : 0;
    }

    bool solve(const glint::Ray& ray, float tMin, float tMax, double* t, Vec3d* p,
               double* s) const {
        Vec3d d(ray.d);
        double denom = glint::dot(g_.n, d);
        // Exact zero only for a direction truly in the plane: rays in the plane miss.
        if (denom == 0) return false;
        Vec3d o(ray.o);
        *t = (g_.offset - glint::dot(g_.n, o)) / denom;
        if (!(std::abs(*t) < std::numeric_limits<double>::infinity()) ||
            !glint::inOpenRange(*t, tMin, tMax))
            return false;
        Vec3d q = o + d * *t;
        // Project onto the plane, so that the point tested (and reported) does not move off it
        // with the error of t (large for grazing rays).
        *s = glint::dot(g_.n, q) - g_.offset;
        *p = q - g_.n * *s;
        return insideLoops((*p)[(g_.dropAxis + 1) % 3], (*p)[(g_.dropAxis + 2) % 3]);
    }

    // Crossing number of a ray from (px, py) towards +x. An edge counts when py is in its
    // half-open y range [y0, y1) -- so a vertex at height py is counted by exactly one of the two
    // edges through it when the boundary passes through, and by none or both when it touches --
    // and when (px, py) is strictly to its left. The orientation is evaluated from the lower
    // endpoint, identically in every polygon that has the edge, so two polygons sharing it
    // agree on which side a point is and count it exactly once between them.
    bool insideLoops(double px, double py) const {
        bool inside = false;
        for (const Edge2& e : g_.edges) {
            if (py < e.y0 || py >= e.y1) continue;
            double orient = (e.x1 - e.x0) * (py - e.y0) - (e.y1 - e.y0) * (px - e.x0);
            if (orient > 0) inside = !inside;
        }
        return inside;
    }

    glint::Vec2f uv(double u, double v) const {
        return {float(std::clamp((u - g_.uMin) * g_.uScale, 0.0, 1.0)),
                float(std::clamp((v - g_.vMin) * g_.vScale, 0.0, 1.0))};
    }

    // The textbook version in float: t, p = o + t d and the crossing test (W. R. Franklin's
    // PNPOLY, which computes each edge's crossing x in the order the loop walks it), with an
    // error bound that ignores the error of t.
    bool intersectNaive(const glint::Ray& ray, float tMin, float tMax, glint::ShapeHit* hit) const {
        float denom = glint::dot(nf_, ray.d);
        if (denom == 0) return false;
        float t = (offsetf_ - glint::dot(nf_, ray.o)) / denom;
        if (!(t > tMin && t < tMax)) return false;
        Vec3f p = ray.o + ray.d * t;
        float px = p[(g_.dropAxis + 1) % 3], py = p[(g_.dropAxis + 2) % 3];
        bool inside = false;
        for (const auto& loop : g_.loops)
            for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
                const Point2f &a = loop[i], &b = loop[j];
                if ((a.y > py) != (b.y > py) && px < (b.x - a.x) * (py - a.y) / (b.y - a.y) + a.x)
                    inside = !inside;
            }
        if (!inside) return false;
        hit->t = t;
        hit->p = p;
        hit->pError = glint::abs(p) * glint::gamma(1);
        hit->ng = hit->ns = nf_;
        hit->uv = uv(glint::dot(Vec3f(g_.s), p), glint::dot(Vec3f(g_.t), p));
        return true;
    }

    Geometry g_;
    Vec3f nf_;
    float offsetf_;
    glint::IntersectMethod method_;
};

constexpr glint::ParamSpec kParams[] = {
    {"points", glint::ParamType::Vec3Array, nullptr, "vertices, loop after loop"},
    {"loop_sizes", glint::ParamType::IntArray, "[]",
     "number of points in each loop (>= 3 each); [] = one loop"},
    {"method", glint::ParamType::String, "\"robust\"",
     "\"robust\" or \"naive\" (textbook float intersection)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Shape, "polygon", "planar polygon with holes (even-odd rule)", kParams,
             Polygon::create)
