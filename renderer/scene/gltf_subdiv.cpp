// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_subdiv.h"

#include "scene/gltf_load.h"

#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace glint::gltf {

namespace {

const char* const kKey = "glint_subdiv";

// The subdiv parameters an extras object may give, by the kind of value each takes; the cage
// arrays (positions, indices, uvs) are the primitive's own.
enum class Kind { String, Number, Integers, Numbers };
const std::pair<const char*, Kind> kParameters[] = {{"method", Kind::String},
                                                    {"rate", Kind::Number},
                                                    {"pixels_per_segment", Kind::Number},
                                                    {"level", Kind::Number},
                                                    {"boundary", Kind::String},
                                                    {"uv_interpolation", Kind::String},
                                                    {"face_sizes", Kind::Integers},
                                                    {"creases", Kind::Integers},
                                                    {"crease_sharpness", Kind::Numbers},
                                                    {"corners", Kind::Integers},
                                                    {"corner_sharpness", Kind::Numbers},
                                                    {"holes", Kind::Integers}};

std::string parameterList() {
    std::string list;
    for (const auto& [name, kind] : kParameters)
        list += (list.empty() ? "" : ", ") + std::string(name);
    return list;
}

// A JSON array of numbers (whole and not negative for Integers), as doubles.
std::vector<double> numbers(const tinygltf::Value& v, Kind kind, const std::string& file,
                            const std::string& at) {
    if (!v.IsArray()) fail(file, "must be an array of numbers", at);
    std::vector<double> out;
    for (size_t i = 0; i < v.ArrayLen(); ++i) {
        const tinygltf::Value& e = v.Get(int(i));
        double x = e.IsNumber() ? e.GetNumberAsDouble() : std::nan("");
        if (!std::isfinite(x))
            fail(file, "must be an array of numbers", at + "/" + std::to_string(i));
        if (kind == Kind::Integers && !(x >= 0 && x == std::floor(x)))
            fail(file, "must be a whole number, not negative", at + "/" + std::to_string(i));
        out.push_back(x);
    }
    return out;
}

// The cage's corners from the triangles: as given, or regrouped into the faces `faceSizes`
// says the triangles fan. Each entry is a glTF vertex index.
std::vector<double> faceCorners(const std::vector<double>& triangles,
                                const std::vector<double>& faceSizes, const std::string& file,
                                const std::string& at) {
    if (faceSizes.empty()) return triangles;
    std::vector<double> corners;
    size_t t = 0;
    const size_t triangleCount = triangles.size() / 3;
    for (size_t f = 0; f < faceSizes.size(); ++f) {
        const size_t n = size_t(faceSizes[f]);
        const std::string face = "face " + std::to_string(f);
        if (n < 3)
            fail(file, face + " has " + std::to_string(n) + " corners; faces take 3 or more", at);
        if (t + (n - 2) > triangleCount)
            fail(file,
                 face + " needs " + std::to_string(n - 2) + " triangles from triangle " +
                     std::to_string(t) + ", but the primitive has " + std::to_string(triangleCount),
                 at);
        const double* first = &triangles[3 * t];
        corners.insert(corners.end(), first, first + 3);
        for (size_t k = 1; k < n - 2; ++k) {
            const double* tri = &triangles[3 * (t + k)];
            // The fan (c0, c_k+1, c_k+2): it starts at the face's first corner and goes on from
            // the previous triangle's last.
            if (tri[0] != first[0] || tri[1] != corners.back())
                fail(file,
                     face + ": triangle " + std::to_string(t + k) + " does not continue the fan " +
                         "of triangle " + std::to_string(t) +
                         " (each of a face's triangles is (c0, c(k+1), c(k+2)))",
                     at);
            corners.push_back(tri[2]);
        }
        t += n - 2;
    }
    if (t != triangleCount)
        fail(file,
             "the faces use " + std::to_string(t) + " of the primitive's " +
                 std::to_string(triangleCount) + " triangles",
             at);
    return corners;
}

}  // namespace

bool wantsSubdivision(const tinygltf::Primitive& prim, const std::string& file,
                      const std::string& ptr) {
    if (!prim.extras.IsObject() || !prim.extras.Has(kKey)) return false;
    const tinygltf::Value& v = prim.extras.Get(kKey);
    if (v.IsBool()) return v.Get<bool>();
    if (!v.IsObject())
        fail(file, "must be true, false or an object of subdiv parameters",
             ptr + "/extras/" + kKey);
    return true;
}

void describeSubdivision(const tinygltf::Primitive& prim, const std::vector<double>& positions,
                         const std::vector<double>& indices, std::vector<double> uvs,
                         const std::string& file, const std::string& ptr, const FileLoc& loc,
                         ParamSet* params) {
    const std::string at = ptr + "/extras/" + kKey;
    const tinygltf::Value& request = prim.extras.Get(kKey);
    const size_t vertices = positions.size() / 3;

    // glTF splits a vertex wherever its attributes differ (a uv seam, a hard normal): one cage
    // vertex per distinct position, numbered in the order of the primitive's vertices, so that
    // the surface is not cut open along the seams.
    std::vector<double> cagePositions;
    std::vector<uint32_t> cageVertex(vertices);
    std::map<std::array<double, 3>, uint32_t> welded;
    for (size_t i = 0; i < vertices; ++i) {
        std::array<double, 3> p{positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
        auto [it, inserted] = welded.try_emplace(p, uint32_t(welded.size()));
        if (inserted) cagePositions.insert(cagePositions.end(), p.begin(), p.end());
        cageVertex[i] = it->second;
    }
    auto toCage = [&](const std::vector<double>& glTFVertices, const std::string& key) {
        std::vector<double> out;
        for (size_t i = 0; i < glTFVertices.size(); ++i) {
            if (glTFVertices[i] >= double(vertices))
                fail(file,
                     "names vertex " + number(glTFVertices[i]) + ", but the primitive has " +
                         std::to_string(vertices),
                     std::string(at).append("/").append(key).append("/").append(std::to_string(i)));
            out.push_back(double(cageVertex[size_t(glTFVertices[i])]));
        }
        return out;
    };

    std::vector<double> faceSizes;
    if (request.IsObject())
        for (const std::string& key : request.Keys()) {
            const tinygltf::Value& v = request.Get(key);
            const std::string keyAt = std::string(at).append("/").append(key);
            const Kind* kind = nullptr;
            for (const auto& [name, k] : kParameters)
                if (key == name) kind = &k;
            if (!kind)
                fail(file,
                     "\"" + key + "\" is not one of the subdiv parameters a glTF cage takes (" +
                         parameterList() + ")",
                     keyAt);
            switch (*kind) {
                case Kind::String:
                    if (!v.IsString()) fail(file, "must be a string", keyAt);
                    params->add(key, loc, ParamValue::ofString(v.Get<std::string>(), loc));
                    break;
                case Kind::Number:
                    if (!v.IsNumber()) fail(file, "must be a number", keyAt);
                    params->add(key, loc, ParamValue::ofNumber(v.GetNumberAsDouble(), loc));
                    break;
                case Kind::Integers:
                case Kind::Numbers: {
                    std::vector<double> values = numbers(v, *kind, file, keyAt);
                    if (key == "face_sizes") {
                        faceSizes = std::move(values);
                        break;
                    }
                    // Creases and corners name the primitive's vertices, which may be split.
                    if (key == "creases" || key == "corners") values = toCage(values, key);
                    params->add(key, loc, ParamValue::ofNumbers(std::move(values), loc));
                    break;
                }
            }
        }

    std::vector<double> corners = faceCorners(indices, faceSizes, file, at + "/face_sizes");
    if (!faceSizes.empty())
        params->add("face_sizes", loc, ParamValue::ofNumbers(std::move(faceSizes), loc));
    else
        params->add("face_sizes", loc,
                    ParamValue::ofNumbers(std::vector<double>(corners.size() / 3, 3), loc));
    if (!uvs.empty()) {
        // Face-varying: each corner keeps the uv of the glTF vertex it was.
        params->add("uvs", loc, ParamValue::ofNumbers(std::move(uvs), loc));
        params->add("uv_indices", loc, ParamValue::ofNumbers(std::vector<double>(corners), loc));
    }
    params->add("indices", loc, ParamValue::ofNumbers(toCage(corners, "indices"), loc));
    params->add("positions", loc, ParamValue::ofNumbers(std::move(cagePositions), loc));
}

}  // namespace glint::gltf
