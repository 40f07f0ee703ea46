// SPDX-License-Identifier: Apache-2.0
// Objects made of flat pieces: triangle, smooth_triangle, mesh, mesh2 and polygon, each a Glint
// mesh or polygon in its own object space. None of them is a solid.
#include "scene/pov/parser.h"

#include <array>
#include <cmath>

namespace glint::pov {

Object Parser::parseTriangle(const Token& t, bool smooth) {
    Object o = openObject(t, "mesh", /*solid=*/false);
    FileLoc loc = peek().loc;
    std::vector<double> p, n;
    for (int i = 0; i < 3; ++i) {
        if (i) accept(",");
        Vec3d v = parseVector3();
        p.insert(p.end(), {v.x, v.y, v.z});
        if (smooth) {
            accept(",");
            Vec3d m = parseVector3();
            n.insert(n.end(), {m.x, m.y, m.z});
        }
    }
    o.params.add("positions", loc, ParamValue::ofNumbers(std::move(p), loc));
    std::vector<double> idx = {0, 1, 2};
    o.params.add("indices", loc, ParamValue::ofNumbers(std::move(idx), loc));
    if (smooth) o.params.add("normals", loc, ParamValue::ofNumbers(std::move(n), loc));
    parseObjectModifiers(o);
    return o;
}

Object Parser::parseMesh(const Token& t) {
    Object o = openObject(t, "mesh", /*solid=*/false);
    FileLoc loc = peek().loc;
    std::vector<double> p, n, idx;
    bool anySmooth = false;
    struct Tri {
        Vec3d v[3], n[3];
        bool smooth;
    };
    std::vector<Tri> tris;
    for (;;) {
        const Token& k = peek();
        if (!k.is("triangle") && !k.is("smooth_triangle")) break;
        Token tt = next();
        Tri tri{};
        tri.smooth = tt.is("smooth_triangle");
        anySmooth |= tri.smooth;
        expect("{");
        for (int i = 0; i < 3; ++i) {
            if (i) accept(",");
            tri.v[i] = parseVector3();
            if (tri.smooth) {
                accept(",");
                tri.n[i] = parseVector3();
            }
        }
        while (!peek().is("}")) {
            Token m = next();
            if (m.is("texture")) {
                warnOnce(m.loc, "per-triangle textures in a mesh are not supported yet");
                expect("{");
                Texture ignored = defaultTexture_;
                parseTextureItems(ignored, m);
            } else {
                fail(m.loc, "expected texture or '}' in a mesh triangle, found " + describe(m));
            }
        }
        expect("}");
        tris.push_back(tri);
    }
    if (tris.empty()) fail(t.loc, "a mesh needs at least one triangle");
    for (const Tri& tri : tris) {
        Vec3d e1{tri.v[1].x - tri.v[0].x, tri.v[1].y - tri.v[0].y, tri.v[1].z - tri.v[0].z};
        Vec3d e2{tri.v[2].x - tri.v[0].x, tri.v[2].y - tri.v[0].y, tri.v[2].z - tri.v[0].z};
        Vec3d fn{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
        for (int i = 0; i < 3; ++i) {
            size_t vertex = p.size() / 3;  // the next vertex's index
            idx.push_back(double(vertex));
            p.insert(p.end(), {tri.v[i].x, tri.v[i].y, tri.v[i].z});
            const Vec3d& m = tri.smooth ? tri.n[i] : fn;
            n.insert(n.end(), {m.x, m.y, m.z});
        }
    }
    o.params.add("positions", loc, ParamValue::ofNumbers(std::move(p), loc));
    o.params.add("indices", loc, ParamValue::ofNumbers(std::move(idx), loc));
    if (anySmooth) o.params.add("normals", loc, ParamValue::ofNumbers(std::move(n), loc));
    parseObjectModifiers(o);
    return o;
}

Object Parser::parseMesh2(const Token& t) {
    Object o = openObject(t, "mesh", /*solid=*/false);
    FileLoc loc = peek().loc;
    std::vector<Vec3d> verts, norms;
    std::vector<std::array<double, 2>> uvs;
    std::vector<std::array<int, 3>> faces, normalFaces, uvFaces;
    auto countThen = [&](const char* what) {
        expect("{");
        double n = parseFloat();
        if (!(n >= 0 && n == std::floor(n))) fail(loc, std::string(what) + " needs a count");
        return truncateTo<size_t>(n);
    };
    auto indexTriple = [&](size_t limit, const char* what) {
        FileLoc l = peek().loc;
        Vec3d v = parseVector3();
        std::array<int, 3> f{truncateTo<int>(v.x), truncateTo<int>(v.y), truncateTo<int>(v.z)};
        for (int i : f)
            if (i < 0 || size_t(i) >= limit)
                fail(l, std::string(what) + " index " + std::to_string(i) + " is out of range (" +
                            std::to_string(limit) + " given)");
        return f;
    };
    for (;;) {
        const Token& k = peek();
        if (k.is("vertex_vectors") || k.is("normal_vectors")) {
            Token w = next();
            size_t n = countThen(w.text.c_str());
            auto& dst = w.is("vertex_vectors") ? verts : norms;
            for (size_t i = 0; i < n; ++i) {
                expect(",");
                dst.push_back(parseVector3());
            }
            expect("}");
        } else if (k.is("uv_vectors")) {
            Token w = next();
            size_t n = countThen("uv_vectors");
            for (size_t i = 0; i < n; ++i) {
                expect(",");
                std::array<double, 5> v = parseVectorN(2);
                uvs.push_back({v[0], v[1]});
            }
            expect("}");
        } else if (k.is("face_indices") || k.is("normal_indices") || k.is("uv_indices")) {
            Token w = next();
            size_t n = countThen(w.text.c_str());
            size_t limit = w.is("face_indices")     ? verts.size()
                           : w.is("normal_indices") ? norms.size()
                                                    : uvs.size();
            auto& dst = w.is("face_indices")     ? faces
                        : w.is("normal_indices") ? normalFaces
                                                 : uvFaces;
            for (size_t i = 0; i < n; ++i) {
                expect(",");
                dst.push_back(indexTriple(limit, w.text.c_str()));
                // Per-face texture indices follow as up to three floats.
                while (peekRaw().is(",") && w.is("face_indices")) {
                    size_t save = frames_.back().pos;
                    next();
                    if (peek().is("<")) {
                        frames_.back().pos = save;
                        break;
                    }
                    parseFloat();
                    warnOnce(w.loc, "per-face textures in mesh2 are not supported yet");
                }
            }
            expect("}");
        } else if (k.is("texture_list")) {
            Token w = next();
            warnOnce(w.loc, "per-face textures in mesh2 are not supported yet");
            skipBlock();
        } else {
            break;
        }
    }
    if (verts.empty() || faces.empty()) fail(t.loc, "mesh2 needs vertex_vectors and face_indices");
    if (!normalFaces.empty() && normalFaces.size() != faces.size())
        fail(t.loc, "mesh2's normal_indices must list as many faces as face_indices");
    if (!uvFaces.empty() && uvFaces.size() != faces.size())
        fail(t.loc, "mesh2's uv_indices must list as many faces as face_indices");
    // Normals without their own indices share the vertices' (POV-Ray's rule).
    if (normalFaces.empty() && !norms.empty()) {
        if (norms.size() != verts.size())
            fail(t.loc, "mesh2 without normal_indices needs one normal per vertex");
        normalFaces = faces;
    }
    if (uvFaces.empty() && !uvs.empty() && uvs.size() == verts.size()) uvFaces = faces;
    std::vector<double> p, n, uv, idx;
    for (size_t f = 0; f < faces.size(); ++f)
        for (int c = 0; c < 3; ++c) {
            size_t vertex = p.size() / 3;  // the next vertex's index
            idx.push_back(double(vertex));
            const Vec3d& v = verts[size_t(faces[f][size_t(c)])];
            p.insert(p.end(), {v.x, v.y, v.z});
            if (!normalFaces.empty()) {
                const Vec3d& m = norms[size_t(normalFaces[f][size_t(c)])];
                n.insert(n.end(), {m.x, m.y, m.z});
            }
            if (!uvFaces.empty()) {
                const auto& w = uvs[size_t(uvFaces[f][size_t(c)])];
                uv.insert(uv.end(), {w[0], w[1]});
            }
        }
    o.params.add("positions", loc, ParamValue::ofNumbers(std::move(p), loc));
    o.params.add("indices", loc, ParamValue::ofNumbers(std::move(idx), loc));
    if (!n.empty()) o.params.add("normals", loc, ParamValue::ofNumbers(std::move(n), loc));
    if (!uv.empty()) o.params.add("uvs", loc, ParamValue::ofNumbers(std::move(uv), loc));
    parseObjectModifiers(o);
    return o;
}

Object Parser::parsePolygon(const Token& t) {
    Object o = openObject(t, "polygon", /*solid=*/false);
    FileLoc loc = peek().loc;
    double count = parseFloat();
    if (!(count >= 3 && count == std::floor(count)))
        fail(loc, "a polygon needs a whole number of at least 3 points");
    std::vector<double> pts, loops;
    std::vector<Vec3d> loop;
    auto close = [&] {
        if (loop.size() < 3) fail(loc, "every polygon loop needs at least 3 points");
        for (const Vec3d& v : loop) pts.insert(pts.end(), {v.x, v.y, v.z});
        loops.push_back(double(loop.size()));
        loop.clear();
    };
    for (int i = 0; i < truncateTo<int>(count); ++i) {
        expect(",");
        FileLoc l = peek().loc;
        Value v = parseExpression();
        if (v.type != Value::Type::Vector) fail(l, "a polygon point must be a vector");
        // A 2D point lies in the z = 0 plane.
        Vec3d p{v.v[0], v.v[1], v.dims >= 3 ? v.v[2] : 0};
        if (!loop.empty() && p == loop.front()) {
            close();
            continue;
        }
        loop.push_back(p);
    }
    if (!loop.empty()) {
        warnOnce(t.loc, "a polygon's last loop is not closed; POV-Ray closes it too");
        close();
    }
    o.params.add("points", loc, ParamValue::ofNumbers(std::move(pts), loc));
    o.params.add("loop_sizes", loc, ParamValue::ofNumbers(std::move(loops), loc));
    parseObjectModifiers(o);
    return o;
}

}  // namespace glint::pov
