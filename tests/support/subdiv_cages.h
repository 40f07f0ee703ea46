// SPDX-License-Identifier: Apache-2.0
// Subdivision cages that tools/chart-subdiv's bench (tests/bench/subdiv_bench.cpp) and the subdiv
// shape's tests share, as the shape's cage keys.
#pragma once

#include <cstdio>
#include <string>

namespace glint::test {

/// A pentagonal prism, pinched and leaning: two five-sided caps (valence-5 centres once refined),
/// five quads, valence-3 corners.
inline const char* const kPentagonalPrism =
    R"("positions": [[1,0,-1],[0.31,0.95,-1],[-0.81,0.59,-1],[-0.81,-0.59,-1],[0.31,-0.95,-1],
                     [0.5,0.2,1.2],[0.1,0.6,1],[-0.5,0.3,1],[-0.4,-0.3,1.1],[0.2,-0.5,1]],
       "face_sizes": [5, 5, 4, 4, 4, 4, 4],
       "indices": [4,3,2,1,0, 5,6,7,8,9, 0,1,6,5, 1,2,7,6, 2,3,8,7, 3,4,9,8, 4,0,5,9])";

/// A shallow dome of 128 triangles, 4 wide: a triangle mesh given to Catmull-Clark, whose every
/// face Embree dices as three patches. Far away OpenSubdiv's uniform level 1 meets a 0.5 px
/// target with less memory than Embree's patches.
inline std::string domeCage() {
    constexpr int n = 8;
    std::string positions, indices;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const double x = -2 + 4.0 * i / n, y = -2 + 4.0 * j / n;
            char p[96];
            std::snprintf(p, sizeof p, "%s[%g,%g,%g]", positions.empty() ? "" : ",", x, y,
                          -0.15 * (x * x + y * y));
            positions += p;
        }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int a = i * (n + 1) + j, b = a + n + 1, c = b + 1, d = a + 1;
            for (int k : {a, b, c, a, c, d}) {
                if (!indices.empty()) indices += ',';
                indices += std::to_string(k);
            }
        }
    std::string sizes = "3";
    for (int f = 1; f < 2 * n * n; ++f) sizes += ",3";
    return R"("positions": [)" + positions + R"(], "face_sizes": [)" + sizes +
           R"(], "indices": [)" + indices + "]";
}

}  // namespace glint::test
