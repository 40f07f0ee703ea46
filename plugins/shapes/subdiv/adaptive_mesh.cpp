// SPDX-License-Identifier: Apache-2.0
#include "adaptive_mesh.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace glint::shapes::subdiv {

namespace {

// Mesh vertices by position. The same point of the limit surface, evaluated from the two patches
// that share it, differs by the evaluation's rounding in double (errorBound, some 1e-14 of the
// cage's size), far below a float ulp of the cage's largest coordinate, and distinct vertices
// lie a dicing segment apart, far above it: points within that ulp are one vertex.
class Welder {
  public:
    explicit Welder(double ulp) : cell_(ulp) {}

    // The vertex at p, and whether it was new.
    std::pair<uint32_t, bool> find(const Vec3d& p, uint32_t next) {
        const std::array<int64_t, 3> k = key(p);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    auto it = cells_.find(hash({k[0] + dx, k[1] + dy, k[2] + dz}));
                    if (it == cells_.end()) continue;
                    for (uint32_t v : it->second)
                        if (maxComponent(abs(points_[v] - p)) <= cell_) return {v, false};
                }
        cells_[hash(k)].push_back(next);
        points_.push_back(p);
        return {next, true};
    }

  private:
    std::array<int64_t, 3> key(const Vec3d& p) const {
        return {int64_t(std::floor(p.x / cell_)), int64_t(std::floor(p.y / cell_)),
                int64_t(std::floor(p.z / cell_))};
    }
    // Collisions only put two cells' vertices in one list: each is still compared by position.
    static uint64_t hash(const std::array<int64_t, 3>& k) {
        return uint64_t(k[0]) * 73856093u ^ uint64_t(k[1]) * 19349663u ^ uint64_t(k[2]) * 83492791u;
    }
    double cell_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
    std::vector<Vec3d> points_;
};

}  // namespace

TriangleMesh tessellatePatches(const LimitSurface& surface, int segments) {
    double largest = 0;
    for (size_t i = 0; i < surface.patchCount(); ++i) {
        const LimitSurface::Patch& p = surface.patch(i);
        largest = std::max({largest, maxComponent(abs(p.lower)), maxComponent(abs(p.upper))});
    }
    // A float ulp at the largest coordinate (the mesh is stored in float).
    int exponent = 0;
    std::frexp(largest, &exponent);
    Welder welder(std::ldexp(1.0, exponent - 24));

    TriangleMesh mesh;
    bool normals = true;
    std::vector<Vec3f> points;  // the welded points, each in float once
    // Mesh vertices by welded point and, on a sharp edge, by the ptex face whose side of it
    // they shade: both sides share the point (no cracks) but not the normal.
    std::unordered_map<uint64_t, uint32_t> vertexOf;
    auto vertex = [&](size_t patch, double u, double v, bool sharp) {
        LimitSurface::Eval e = surface.evaluate(patch, u, v);
        const uint32_t point = welder.find(e.p, uint32_t(points.size())).first;
        if (point == points.size()) points.push_back(Vec3f(e.p));
        const uint32_t side = sharp ? uint32_t(surface.patch(patch).ptexFace) + 1 : 0;
        auto [it, fresh] =
            vertexOf.try_emplace(uint64_t(point) << 32 | side, uint32_t(mesh.positions.size()));
        if (fresh) {
            mesh.positions.push_back(points[point]);
            Vec3d n = cross(e.du, e.dv);
            const double len = length(n);
            // Without a tangent plane at some vertex, the mesh keeps geometric normals, as
            // mesh shapes do.
            normals = normals && len > 0;
            mesh.normals.push_back(len > 0 ? Vec3f(n / len) : Vec3f{});
        }
        return it->second;
    };
    const int n = segments;
    std::vector<uint32_t> grid(size_t(n + 1) * size_t(n + 1));
    for (size_t i = 0; i < surface.patchCount(); ++i) {
        const LimitSurface::Patch& p = surface.patch(i);
        const double h = p.size / n;
        for (int b = 0; b <= n; ++b)
            for (int a = 0; a <= n; ++a) {
                const bool sharp = (b == 0 && (p.boundary & 1u)) || (a == n && (p.boundary & 2u)) ||
                                   (b == n && (p.boundary & 4u)) || (a == 0 && (p.boundary & 8u));
                grid[size_t(b) * size_t(n + 1) + size_t(a)] =
                    vertex(i, p.u0 + a * h, p.v0 + b * h, sharp);
            }
        auto g = [&](int a, int b) { return grid[size_t(b) * size_t(n + 1) + size_t(a)]; };
        for (int b = 0; b < n; ++b)
            for (int a = 0; a < n; ++a) {
                // The cell's corners counter-clockwise in (u, v), with the midpoint of each side
                // that lies on a transition edge (where the neighbour has twice the vertices).
                std::vector<uint32_t> ring;
                // Transition edges join patches of one smooth side.
                auto mid = [&](double ua, double va) { ring.push_back(vertex(i, ua, va, false)); };
                const double u = p.u0 + a * h, v = p.v0 + b * h;
                ring.push_back(g(a, b));
                if (b == 0 && (p.transition & 1u)) mid(u + h / 2, v);
                ring.push_back(g(a + 1, b));
                if (a == n - 1 && (p.transition & 2u)) mid(u + h, v + h / 2);
                ring.push_back(g(a + 1, b + 1));
                if (b == n - 1 && (p.transition & 4u)) mid(u + h / 2, v + h);
                ring.push_back(g(a, b + 1));
                if (a == 0 && (p.transition & 8u)) mid(u, v + h / 2);
                if (ring.size() == 4) {
                    mesh.indices.insert(mesh.indices.end(),
                                        {ring[0], ring[1], ring[2], ring[0], ring[2], ring[3]});
                    continue;
                }
                // A fan about the cell's centre joins the split sides to the others.
                const uint32_t centre = vertex(i, u + h / 2, v + h / 2, false);
                for (size_t k = 0; k < ring.size(); ++k)
                    mesh.indices.insert(mesh.indices.end(),
                                        {centre, ring[k], ring[(k + 1) % ring.size()]});
            }
    }
    if (!normals) mesh.normals.clear();
    return mesh;
}

}  // namespace glint::shapes::subdiv
