// SPDX-License-Identifier: Apache-2.0
#include "obj_cage.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>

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
        } else if (kw == "f") {
            uint32_t n = 0;
            for (p = skipBlanks(p, end); p < end; p = skipBlanks(p, end)) {
                const char* start = p;
                int index = 0;
                auto [next, ec] = std::from_chars(p, end, index);
                if (ec != std::errc() || index == 0) fail(start, "expected a vertex index");
                p = next;
                // v/vt/vn: the vertex is all a cage uses.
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
            cage->faceSizes.push_back(n);
            where->faceLines.push_back(FileLoc{path, lineNo, 1});
        }
        // Other statements (vt, vn, o, g, s, usemtl, mtllib) carry nothing a cage uses.
    }
    if (cage->faceSizes.empty()) throwError(FileLoc{path}, "cage file has no faces");
}

}  // namespace glint::shapes::subdiv
