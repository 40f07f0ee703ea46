// SPDX-License-Identifier: Apache-2.0
// The `area_*` parameters that give the point and spot lights POV-Ray's area_light: the grid
// their shadows are sampled on (glint/area_grid.h). One reader and one list of specs, spliced into
// both lights' schemas.
#pragma once

#include <glint/glint.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

namespace glint::lights {

/// The grid's points per axis are at most this many: a 1024 x 1024 grid already traces a million
/// shadow rays where its corners disagree.
constexpr int kMaxAreaGridSize = 1024;

// clang-format off
#define GLINT_AREA_GRID_PARAMS                                                                      \
    {"area_axis1", glint::ParamType::Vec3, "[0, 0, 0]",                                            \
     "area_light: the shadow grid's first side (zero: no grid)"},                                   \
    {"area_axis2", glint::ParamType::Vec3, "[0, 0, 0]", "area_light: its second side"},            \
    {"area_size1", glint::ParamType::Int, "1", "area_light: points along area_axis1 (1 to 1024)"}, \
    {"area_size2", glint::ParamType::Int, "1", "area_light: points along area_axis2 (1 to 1024)"}, \
    {"area_adaptive", glint::ParamType::Int, "0",                                                  \
     "area_light: subdivision levels taken before corners must disagree"},                          \
    {"area_circular", glint::ParamType::Bool, "false", "area_light: the grid squeezed into a disc"}, \
    {"area_orient", glint::ParamType::Bool, "false",                                               \
     "area_light: the grid turned square to each lit point"}
// clang-format on

/// The grid the parameters describe around `centre` (render space), or none when both axes are
/// zero and both sizes 1 (a plain point or spot light).
inline std::optional<AreaGrid> readAreaGrid(const ParamDict& params, const Vec3f& centre) {
    AreaGrid g;
    g.centre = centre;
    g.axis1 = params.getRenderVector("area_axis1");
    g.axis2 = params.getRenderVector("area_axis2");
    int sizes[2] = {params.getInt("area_size1"), params.getInt("area_size2")};
    const char* sizeNames[2] = {"area_size1", "area_size2"};
    for (int k = 0; k < 2; ++k)
        if (sizes[k] < 1 || sizes[k] > kMaxAreaGridSize)
            params.error(sizeNames[k], "must be from 1 to " + std::to_string(kMaxAreaGridSize) +
                                           ", not " + std::to_string(sizes[k]));
    int adaptive = params.getInt("area_adaptive");
    if (adaptive < 0) params.error("area_adaptive", "must not be negative");
    g.size1 = uint32_t(sizes[0]);
    g.size2 = uint32_t(sizes[1]);
    g.adaptive = uint32_t(adaptive);
    g.circular = params.getBool("area_circular");
    g.orient = params.getBool("area_orient");
    bool noAxes = length(g.axis1) == 0 && length(g.axis2) == 0;
    if (noAxes && g.size1 == 1 && g.size2 == 1) return std::nullopt;
    if (!std::isfinite(dot(g.axis1, g.axis1)) || !std::isfinite(dot(g.axis2, g.axis2)))
        params.error("area_axis1", "the grid's axes must be finite");
    return g;
}

}  // namespace glint::lights
