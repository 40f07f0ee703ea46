// SPDX-License-Identifier: Apache-2.0
// POV-Ray 3.7's pattern functions: the value in [0, 1] (0, 1, 2 for the block patterns) that a
// pigment's colour map is indexed by, at a point in the pattern's own space. Each follows POV-Ray's
// formula, its turbulence (the classic `turbulence` warp, and the patterns that read turbulence
// themselves), and its frequency, phase and wave shaping (Evaluate_TPat), so that values match
// POV-Ray's to rounding.
#pragma once

#include "noise/povray_noise.h"

#include <glint/math.h>

#include <optional>
#include <string_view>

namespace glint::povray {

enum class PatternType {
    Checker,
    Hexagon,
    Brick,
    Gradient,
    Radial,
    Onion,
    Spiral1,
    Spiral2,
    Leopard,
    Marble,
    Wood,
    Agate,
    Granite,
    Bozo,
    Spotted,
    Wrinkles,
    Crackle,
    Bumps,
    Dents,
    Ripples,
    Waves,
};

/// The pattern named `name` (POV-Ray's keyword), if there is one.
std::optional<PatternType> patternByName(std::string_view name);
/// The keywords patternByName() knows, comma-separated, for error messages.
const char* patternNames();
/// Checker, hexagon and brick: their values index a list of colours, not a colour map.
bool isBlockPattern(PatternType type);

enum class Wave { Ramp, Triangle, Sine, Scallop, Cubic, Poly };
std::optional<Wave> waveByName(std::string_view name);

/// One pattern with its modifiers, as POV-Ray holds them after parsing.
struct Pattern {
    PatternType type = PatternType::Bozo;
    Vec3d gradient{1, 0, 0};  // unit
    int arms = 0;
    Vec3d brickSize{8, 3, 4.5};
    double mortar = 0.5;
    double agateTurb = 1;
    double crackleMetric = 2;
    double crackleOffset = 0;
    Vec3d crackleForm{-1, 1, 0};
    bool crackleSolid = false;
    /// The classic `turbulence` warp; also what agate, marble, spiral and wood read.
    Turbulence turbulence;
    /// Whether a turbulence warp exists (given, or agate's implicit one).
    bool hasTurbulence = false;
    int noiseGenerator = 2;
    /// 0 for the block patterns, which POV-Ray leaves unshaped.
    double frequency = 1;
    double phase = 0;
    Wave wave = Wave::Ramp;
    double exponent = 1;

    /// The pattern's value at p (pattern space), after turbulence, frequency, phase and wave:
    /// valueAt(warp(p)).
    double value(const Vec3d& p) const { return valueAt(warp(p)); }
    /// POV-Ray's Warp_EPoint: p clamped to its coordinate limit, then displaced by the classic
    /// turbulence warp (except for the patterns that read turbulence themselves).
    Vec3d warp(const Vec3d& p) const;
    /// The value at a point warp() already gave: the formula, frequency, phase and wave
    /// (Evaluate_TPat). Slope normals evaluate it around one warped point, as POV-Ray does.
    double valueAt(const Vec3d& warped) const;

  private:
    double raw(const Vec3d& p) const;
};

/// The waves and ripples patterns' sources and frequencies: POV-Ray's 10 (number_of_waves).
struct WaveSources {
    Vec3d source[10];
    double frequency[10];
};
const WaveSources& waveSources();

}  // namespace glint::povray
