// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_tangents.h"

#include <glint/math.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace glint::gltf {

namespace {

// MikkTSpace's test for zero: its float computations call anything at or below the smallest
// normal float zero, and so must this, or near-degenerate triangles would group differently.
constexpr double kFloatMin = std::numeric_limits<float>::min();

bool notZero(double x) {
    return std::abs(x) > kFloatMin;
}
bool notZero(const Vec3d& v) {
    return notZero(v.x) || notZero(v.y) || notZero(v.z);
}

// The part of `v` in the plane of unit `n`, unit where it is not zero (MikkTSpace projects and
// normalises so).
Vec3d projected(const Vec3d& v, const Vec3d& n) {
    Vec3d p = v - n * dot(n, v);
    return notZero(p) ? normalize(p) : p;
}

// A vertex's welding key: position, normal and uv, with -0 made +0 (equal as MikkTSpace
// compares).
using WeldKey = std::array<uint64_t, 8>;

struct WeldHash {
    size_t operator()(const WeldKey& k) const {
        uint64_t h = 1469598103934665603ULL;
        for (uint64_t x : k) h = (h ^ x) * 1099511628211ULL;
        return size_t(h);
    }
};

uint64_t bitsOf(double x) {
    x += 0.0;  // -0 + 0 = +0
    uint64_t b = 0;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

struct Triangle {
    std::array<uint32_t, 3> w{};                   // welded corners
    Vec3d os, ot;                                  // unit dp/du, dp/dv (zero where they vanish)
    bool orient = false;                           // uv area > 0
    bool groupWithAny = true;                      // zero uv area or derivatives: joins any group
    std::array<int32_t, 3> neighbour{-1, -1, -1};  // across edge (i, i + 1)
    std::array<int32_t, 3> group{-1, -1, -1};      // of corner i
};

struct Group {
    uint32_t vertex = 0;  // welded
    bool orient = false;
    std::vector<uint32_t> triangles;
};

}  // namespace

GeneratedTangents generateTangents(const std::vector<double>& positions,
                                   const std::vector<double>& normals,
                                   const std::vector<double>& uvs,
                                   const std::vector<double>& indices) {
    const size_t vertexCount = positions.size() / 3, triangleCount = indices.size() / 3;
    auto position = [&](size_t v) {
        return Vec3d{positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]};
    };
    // Unit, as MikkTSpace expects them; a zero normal (which the mesh shape refuses to shade
    // with) stays zero rather than NaN.
    auto normal = [&](size_t v) {
        Vec3d n{normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]};
        double len = length(n);
        return len > 0 ? n / len : n;
    };

    // Weld: each vertex becomes the first vertex equal to it.
    std::vector<uint32_t> weld(vertexCount);
    {
        std::unordered_map<WeldKey, uint32_t, WeldHash> first;
        first.reserve(vertexCount);
        for (size_t v = 0; v < vertexCount; ++v) {
            WeldKey k{bitsOf(positions[3 * v]),     bitsOf(positions[3 * v + 1]),
                      bitsOf(positions[3 * v + 2]), bitsOf(normals[3 * v]),
                      bitsOf(normals[3 * v + 1]),   bitsOf(normals[3 * v + 2]),
                      bitsOf(uvs[2 * v]),           bitsOf(uvs[2 * v + 1])};
            weld[v] = first.try_emplace(k, uint32_t(v)).first->second;
        }
    }
    auto vertexOf = [&](size_t corner) { return size_t(indices[corner]); };

    // Good triangles in their order (MikkTSpace moves the degenerate ones behind them).
    std::vector<uint32_t> good;
    std::vector<uint32_t> degenerate;
    for (size_t t = 0; t < triangleCount; ++t) {
        Vec3d p0 = position(vertexOf(3 * t)), p1 = position(vertexOf(3 * t + 1)),
              p2 = position(vertexOf(3 * t + 2));
        (p0 == p1 || p0 == p2 || p1 == p2 ? degenerate : good).push_back(uint32_t(t));
    }
    std::vector<Triangle> tris(good.size());
    for (size_t g = 0; g < good.size(); ++g) {
        const size_t t = good[g];
        Triangle& tri = tris[g];
        for (int i = 0; i < 3; ++i) tri.w[size_t(i)] = weld[vertexOf(3 * t + size_t(i))];
        Vec3d p1 = position(tri.w[0]), p2 = position(tri.w[1]), p3 = position(tri.w[2]);
        auto uv = [&](uint32_t v) { return std::array<double, 2>{uvs[2 * v], uvs[2 * v + 1]}; };
        auto t1 = uv(tri.w[0]), t2 = uv(tri.w[1]), t3 = uv(tri.w[2]);
        double t21x = t2[0] - t1[0], t21y = t2[1] - t1[1];
        double t31x = t3[0] - t1[0], t31y = t3[1] - t1[1];
        Vec3d d1 = p2 - p1, d2 = p3 - p1;
        double area = t21x * t31y - t21y * t31x;  // twice the signed uv area
        Vec3d os = d1 * t31y - d2 * t21y;         // area * dp/du
        Vec3d ot = d1 * -t31x + d2 * t21x;        // area * dp/dv
        tri.orient = area > 0;
        if (notZero(area)) {
            double sign = tri.orient ? 1 : -1, lenS = length(os), lenT = length(ot);
            if (notZero(lenS)) tri.os = os * (sign / lenS);
            if (notZero(lenT)) tri.ot = ot * (sign / lenT);
            if (notZero(lenS / std::abs(area)) && notZero(lenT / std::abs(area)))
                tri.groupWithAny = false;
        }
    }

    // Neighbours: edges of opposite direction between the same welded vertices, paired in the
    // order (lower vertex, higher vertex, triangle), first come first paired, as MikkTSpace's
    // sorted edge list pairs them where more than two triangles share an edge.
    {
        struct Edge {
            uint32_t lo, hi, tri;
            int edge;
        };
        std::vector<Edge> edges;
        edges.reserve(3 * tris.size());
        for (size_t t = 0; t < tris.size(); ++t)
            for (int i = 0; i < 3; ++i) {
                uint32_t a = tris[t].w[size_t(i)], b = tris[t].w[size_t((i + 1) % 3)];
                edges.push_back({std::min(a, b), std::max(a, b), uint32_t(t), i});
            }
        std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
            return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri);
        });
        for (size_t e = 0; e < edges.size(); ++e) {
            Triangle& a = tris[edges[e].tri];
            const int ea = edges[e].edge;
            if (a.neighbour[size_t(ea)] >= 0) continue;
            uint32_t from = a.w[size_t(ea)], to = a.w[size_t((ea + 1) % 3)];
            for (size_t f = e + 1;
                 f < edges.size() && edges[f].lo == edges[e].lo && edges[f].hi == edges[e].hi;
                 ++f) {
                Triangle& b = tris[edges[f].tri];
                const int eb = edges[f].edge;
                if (b.w[size_t(eb)] == to && b.w[size_t((eb + 1) % 3)] == from &&
                    b.neighbour[size_t(eb)] < 0) {
                    a.neighbour[size_t(ea)] = int32_t(edges[f].tri);
                    b.neighbour[size_t(eb)] = int32_t(edges[e].tri);
                    break;
                }
            }
        }
    }

    // Groups: from each good corner not yet grouped, the triangles around its vertex reached
    // across edges with the same orientation, depth first as MikkTSpace recurses (the first
    // group to reach a group-with-any triangle sets its orientation).
    std::vector<Group> groups;
    std::vector<uint32_t> stack;
    for (size_t t = 0; t < tris.size(); ++t)
        for (size_t i = 0; i < 3; ++i) {
            if (tris[t].groupWithAny || tris[t].group[i] >= 0) continue;
            const auto g = int32_t(groups.size());
            groups.push_back({tris[t].w[i], tris[t].orient, {uint32_t(t)}});
            tris[t].group[i] = g;
            auto pushNeighbours = [&](const Triangle& tri, size_t corner) {
                // The right neighbour waits for the left one's whole fan, as in a recursion.
                if (int32_t r = tri.neighbour[(corner + 2) % 3]; r >= 0)
                    stack.push_back(uint32_t(r));
                if (int32_t l = tri.neighbour[corner]; l >= 0) stack.push_back(uint32_t(l));
            };
            pushNeighbours(tris[t], i);
            while (!stack.empty()) {
                Triangle& tri = tris[stack.back()];
                const uint32_t index = stack.back();
                stack.pop_back();
                Group& group = groups[size_t(g)];
                size_t c = tri.w[0] == group.vertex ? 0 : tri.w[1] == group.vertex ? 1 : 2;
                if (tri.group[c] >= 0) continue;
                if (tri.groupWithAny && tri.group[0] < 0 && tri.group[1] < 0 && tri.group[2] < 0)
                    tri.orient = group.orient;
                if (tri.orient != group.orient) continue;
                group.triangles.push_back(index);
                tri.group[c] = g;
                pushNeighbours(tri, c);
            }
        }

    // Each group's tangent: its good triangles' dp/du in the vertex's tangent plane, weighted
    // by the corner's angle there.
    std::vector<Vec3d> groupTangent(groups.size());
    for (size_t g = 0; g < groups.size(); ++g) {
        const Group& group = groups[g];
        const Vec3d n = normal(group.vertex);
        Vec3d sum;
        for (uint32_t t : group.triangles) {
            const Triangle& tri = tris[t];
            if (tri.groupWithAny) continue;
            size_t c = tri.w[0] == group.vertex ? 0 : tri.w[1] == group.vertex ? 1 : 2;
            Vec3d p = position(tri.w[c]);
            Vec3d e1 = projected(position(tri.w[(c + 2) % 3]) - p, n);
            Vec3d e2 = projected(position(tri.w[(c + 1) % 3]) - p, n);
            double angle = std::acos(std::clamp(dot(e1, e2), -1.0, 1.0));
            sum += projected(tri.os, n) * angle;
        }
        groupTangent[g] = notZero(sum) ? normalize(sum) : sum;
    }

    // A tangent space per corner: its group's, MikkTSpace's default outside any, and for a
    // degenerate triangle's corner the first good corner's of the same welded vertex.
    constexpr int64_t kDefault = -1;
    std::vector<int64_t> cornerSpace(indices.size(), kDefault);
    std::vector<int64_t> firstOfWelded(vertexCount, kDefault - 1);
    for (size_t g = 0; g < good.size(); ++g)
        for (size_t i = 0; i < 3; ++i) {
            int64_t s = tris[g].group[i];
            cornerSpace[3 * size_t(good[g]) + i] = s;
            int64_t& first = firstOfWelded[tris[g].w[i]];
            if (first == kDefault - 1) first = s;
        }
    for (uint32_t t : degenerate)
        for (size_t i = 0; i < 3; ++i) {
            int64_t first = firstOfWelded[weld[vertexOf(3 * size_t(t) + i)]];
            cornerSpace[3 * size_t(t) + i] = first == kDefault - 1 ? kDefault : first;
        }

    // One vertex per (vertex, tangent space): the first keeps the vertex's index.
    GeneratedTangents out;
    out.tangents.assign(4 * vertexCount, 0);
    out.indices = indices;
    auto put = [&](size_t v, int64_t space) {
        Vec3d t = space >= 0 ? groupTangent[size_t(space)] : Vec3d{1, 0, 0};
        bool orient = space >= 0 && groups[size_t(space)].orient;
        out.tangents[4 * v] = t.x;
        out.tangents[4 * v + 1] = t.y;
        out.tangents[4 * v + 2] = t.z;
        out.tangents[4 * v + 3] = orient ? 1 : -1;
    };
    constexpr int64_t kUnset = std::numeric_limits<int64_t>::min();
    std::vector<int64_t> spaceOf(vertexCount, kUnset);
    std::map<std::pair<size_t, int64_t>, size_t> split;
    for (size_t c = 0; c < indices.size(); ++c) {
        const size_t v = vertexOf(c);
        const int64_t s = cornerSpace[c];
        if (spaceOf[v] == kUnset) {
            spaceOf[v] = s;
            put(v, s);
        } else if (spaceOf[v] != s) {
            auto [it, inserted] = split.try_emplace({v, s}, vertexCount + out.copies.size());
            if (inserted) {
                out.copies.push_back(v);
                out.tangents.resize(out.tangents.size() + 4);
                put(it->second, s);
            }
            out.indices[c] = double(it->second);
        }
    }
    for (size_t v = 0; v < vertexCount; ++v)
        if (spaceOf[v] == kUnset) put(v, kDefault);  // in no triangle
    return out;
}

int normalMapUvSet(const tinygltf::Material& material) {
    auto setOf = [](double texCoord, const tinygltf::ExtensionMap& extensions) {
        if (auto it = extensions.find("KHR_texture_transform");
            it != extensions.end() && it->second.IsObject() && it->second.Has("texCoord") &&
            it->second.Get("texCoord").IsNumber())
            texCoord = it->second.Get("texCoord").GetNumberAsDouble();
        return texCoord == 0 ? 0 : texCoord == 1 ? 1 : -1;
    };
    if (material.normalTexture.index >= 0)
        return setOf(material.normalTexture.texCoord, material.normalTexture.extensions);
    auto it = material.extensions.find("KHR_materials_clearcoat");
    if (it == material.extensions.end() || !it->second.IsObject() ||
        !it->second.Has("clearcoatNormalTexture"))
        return -1;
    const tinygltf::Value& info = it->second.Get("clearcoatNormalTexture");
    if (!info.IsObject() || !info.Has("index")) return -1;
    double texCoord = 0;
    if (info.Has("texCoord") && info.Get("texCoord").IsNumber())
        texCoord = info.Get("texCoord").GetNumberAsDouble();
    tinygltf::ExtensionMap extensions;
    if (info.Has("extensions") && info.Get("extensions").IsObject())
        for (const std::string& name : info.Get("extensions").Keys())
            extensions[name] = info.Get("extensions").Get(name);
    return setOf(texCoord, extensions);
}

void appendCopies(std::vector<double>& values, size_t components,
                  const std::vector<size_t>& copies) {
    values.reserve(values.size() + components * copies.size());
    for (size_t v : copies)
        for (size_t k = 0; k < components; ++k) values.push_back(values[components * v + k]);
}

}  // namespace glint::gltf
