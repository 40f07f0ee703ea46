// SPDX-License-Identifier: Apache-2.0
#include "obj_cage.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

namespace glint::shapes::subdiv {

void readObjCage(const std::string& path, const FileLoc& paramLoc, SubdivisionCage* cage,
                 CageLocations* where) {
    std::ifstream in(path);
    if (!in) throwError(paramLoc, "cannot open cage file '" + path + "': " + std::strerror(errno));
    std::string line;
    int lineNo = 0;
    auto fail = [&](const char* at, const std::string& message) {
        throwError(FileLoc{path, lineNo, int(at - line.data()) + 1}, message);
    };
    auto skipBlanks = [](const char* p, const char* end) {
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
        return p;
    };
    where->positions = FileLoc{path};
    where->indices = FileLoc{path};
    // Texture coordinates: every face corner names one (v/vt, v/vt/vn), or none does.
    std::vector<Vec2f> vt;
    std::vector<uint32_t> uvIndices;
    int facesWithUvs = 0, facesWithout = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const char* p = skipBlanks(line.data(), line.data() + line.size());
        const char* end = line.data() + line.size();
        if (p == end || *p == '#') continue;
        const char* word = p;
        while (p < end && *p != ' ' && *p != '\t') ++p;
        std::string_view kw(word, size_t(p - word));
        if (kw == "v") {
            float xyz[3];
            for (float& c : xyz) {
                p = skipBlanks(p, end);
                const char* start = p;
                if (p < end && *p == '+') ++p;  // from_chars takes no leading '+'
                auto [next, ec] = std::from_chars(p, end, c);
                if (ec == std::errc::result_out_of_range) fail(start, "number out of float range");
                if (ec != std::errc()) fail(start, "expected three coordinates");
                if (!std::isfinite(c)) fail(start, "coordinate is not finite");
                p = next;
            }
            cage->positions.push_back({xyz[0], xyz[1], xyz[2]});
        } else if (kw == "vt") {
            float uv[2] = {0, 0};  // v is optional, w is not used
            for (int k = 0; k < 2; ++k) {
                p = skipBlanks(p, end);
                if (k == 1 && (p == end || *p == '#')) break;
                const char* start = p;
                if (p < end && *p == '+') ++p;
                auto [next, ec] = std::from_chars(p, end, uv[k]);
                if (ec == std::errc::result_out_of_range) fail(start, "number out of float range");
                if (ec != std::errc()) fail(start, "expected a texture coordinate");
                if (!std::isfinite(uv[k])) fail(start, "texture coordinate is not finite");
                p = next;
            }
            vt.push_back({uv[0], uv[1]});
        } else if (kw == "f") {
            uint32_t n = 0;
            bool withUvs = false, without = false;
            for (p = skipBlanks(p, end); p < end; p = skipBlanks(p, end)) {
                const char* start = p;
                int index = 0;
                auto [next, ec] = std::from_chars(p, end, index);
                if (ec != std::errc() || index == 0) fail(start, "expected a vertex index");
                p = next;
                // v/vt/vn: the vertex and its texture coordinate; the surface has its own
                // normals.
                if (p < end && *p == '/' && p + 1 < end && p[1] != '/') {
                    const char* uvStart = ++p;
                    int uvIndex = 0;
                    auto [uvNext, uvEc] = std::from_chars(p, end, uvIndex);
                    if (uvEc != std::errc() || uvIndex == 0)
                        fail(uvStart, "expected a texture coordinate index");
                    p = uvNext;
                    long uv = uvIndex > 0 ? long(uvIndex) - 1 : long(vt.size()) + uvIndex;
                    if (uv < 0 || size_t(uv) >= vt.size())
                        fail(uvStart, "texture coordinate index " + std::to_string(uvIndex) +
                                          " is out of range (" + std::to_string(vt.size()) +
                                          " defined)");
                    uvIndices.push_back(uint32_t(uv));
                    withUvs = true;
                } else {
                    without = true;
                }
                while (p < end && *p != ' ' && *p != '\t') {
                    if (*p != '/' && (*p < '0' || *p > '9') && *p != '-')
                        fail(p, "a face corner is v, v/vt, v//vn or v/vt/vn");
                    ++p;
                }
                // Negative indices count back from the latest vertex.
                long resolved = index > 0 ? long(index) - 1 : long(cage->positions.size()) + index;
                if (resolved < 0 || size_t(resolved) >= cage->positions.size())
                    fail(start, "vertex index " + std::to_string(index) + " is out of range (" +
                                    std::to_string(cage->positions.size()) + " defined)");
                cage->indices.push_back(uint32_t(resolved));
                ++n;
            }
            if (withUvs && without)
                fail(line.data(),
                     "some corners of the face give a texture coordinate and some "
                     "do not: give one for every corner, or none");
            facesWithUvs += withUvs;
            facesWithout += without;
            if (facesWithUvs > 0 && facesWithout > 0)
                fail(line.data(),
                     "this face's corners " + std::string(withUvs ? "give" : "give no") +
                         " texture coordinates, an earlier face's " + (withUvs ? "do not" : "do") +
                         ": give them for every face, or none");
            cage->faceSizes.push_back(n);
            where->faceLines.push_back(FileLoc{path, lineNo, 1});
        }
        // Other statements (vn, o, g, s, usemtl, mtllib) carry nothing a cage uses.
    }
    if (cage->faceSizes.empty()) throwError(FileLoc{path}, "cage file has no faces");
    if (facesWithUvs > 0) {
        cage->uvs = std::move(vt);
        cage->uvIndices = std::move(uvIndices);
    }
}

}  // namespace glint::shapes::subdiv
