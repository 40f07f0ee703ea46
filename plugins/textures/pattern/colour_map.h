// SPDX-License-Identifier: Apache-2.0
// POV-Ray's colour maps: a pattern value looked up in a list of (value, colour) entries,
// interpolated between the two entries around it (Search_Blend_Map and Compute_Pigment), and
// the default maps POV-Ray gives the patterns a scene leaves without one.
#pragma once

#include "patterns.h"

#include <glint/math.h>

#include <vector>

namespace glint::povray {

/// A colour with POV-Ray's filter and transmit channels (rgbft).
struct Rgbft {
    double r = 0, g = 0, b = 0, f = 0, t = 0;
};

struct MapEntry {
    double value;
    Rgbft colour;
};

/// The entries around `value` in a map sorted by non-decreasing value, as POV-Ray's
/// Search_Blend_Map finds them: below the first entry the first alone, above the last the last,
/// an entry equal to the value alone (`prev == cur` then), else the pair with prev->value <
/// value < cur->value. The map has at least one entry.
template <class Entry>
void mapNeighbours(const std::vector<Entry>& entries, double value, const Entry** prev,
                   const Entry** cur) {
    *cur = *prev = &entries.back();
    if (value < entries.back().value) {
        *cur = *prev = &entries.front();
        while (value > (*cur)->value) *prev = (*cur)++;
    }
    if (value == (*cur)->value) *prev = *cur;
}

class ColourMap {
  public:
    ColourMap() = default;
    /// Entries in non-decreasing order of value (the caller checks), at least one.
    explicit ColourMap(std::vector<MapEntry> entries) : entries_(std::move(entries)) {}

    Rgbft at(double value) const {
        // Between two entries the blend of the pair around the value.
        const MapEntry *prev, *cur;
        mapNeighbours(entries_, value, &prev, &cur);
        if (prev == cur) return cur->colour;
        double f = (value - prev->value) / (cur->value - prev->value);
        const Rgbft &a = prev->colour, &b = cur->colour;
        return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b),
                a.f + f * (b.f - a.f), a.t + f * (b.t - a.t)};
    }

    /// POV-Ray's map for a pattern given none (pigment.cpp's default maps).
    static ColourMap defaultFor(PatternType type);

  private:
    std::vector<MapEntry> entries_;
};

}  // namespace glint::povray
