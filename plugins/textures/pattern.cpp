// SPDX-License-Identifier: Apache-2.0
/**
 * pattern — POV-Ray 3.7's pigment patterns, with its noise, turbulence and colour maps.
 *
 * | parameter       | type      | default     | meaning                                     |
 * |-----------------|-----------|-------------|---------------------------------------------|
 * | pattern         | string    | required    | POV-Ray's keyword: checker, hexagon, brick, |
 * |                 |           |             | gradient, radial, onion, spiral1, spiral2,  |
 * |                 |           |             | leopard, marble, wood, agate, granite,      |
 * |                 |           |             | bozo, spotted, wrinkles, crackle, bumps,    |
 * |                 |           |             | dents, ripples, waves                       |
 * | colour_map      | float[]   | []          | color_map: 6 numbers an entry, [value, r,   |
 * |                 |           |             | g, b, filter, transmit], values ascending;  |
 * |                 |           |             | [] for POV-Ray's default map                |
 * | colours         | float[]   | []          | block patterns (checker, hexagon, brick):   |
 * |                 |           |             | up to 2 (3 for hexagon) colours of 5        |
 * |                 |           |             | numbers [r, g, b, filter, transmit]; those  |
 * |                 |           |             | not given are POV-Ray's defaults            |
 * | gradient        | vec3      | [0, 1, 0]   | gradient: the direction (normalised)        |
 * | arms            | float     | 0           | spiral1, spiral2: arms (truncated, as       |
 * |                 |           |             | POV-Ray does)                               |
 * | brick_size      | vec3      | [8, 3, 4.5] | brick: the brick's size                     |
 * | mortar          | float     | 0.5         | brick: the mortar's width                   |
 * | agate_turb      | float     | 1           | agate: the scale of its turbulence          |
 * | metric          | float     | 2           | crackle: the distance metric's exponent     |
 * | offset          | float     | 0           | crackle: added to every distance            |
 * | form            | vec3      | [-1, 1, 0]  | crackle: weights of the three distances     |
 * | solid           | bool      | false       | crackle: one noise value per cell           |
 * | turbulence      | vec3      | [0, 0, 0]   | the turbulence warp's strength per axis     |
 * | octaves         | int       | 6           | turbulence octaves, 1 to 10                 |
 * | omega           | float     | 0.5         | each octave's amplitude over the last's     |
 * | lambda          | float     | 2           | each octave's frequency over the last's     |
 * | frequency       | float     | 1           | times the value before the map (POV-Ray's   |
 * |                 |           |             | 0, no wrapping, for block patterns)         |
 * | phase           | float     | 0           | added to the value after frequency          |
 * | wave            | string    | ""          | ramp, triangle, sine, scallop, cubic or     |
 * |                 |           |             | poly; "" for the pattern's own (triangle    |
 * |                 |           |             | for marble, wood, spiral1, spiral2; ramp)   |
 * | exponent        | float     | 1           | poly wave: the exponent                     |
 * | noise_generator | int       | 2           | 1 (original), 2 (range-corrected, POV-Ray   |
 * |                 |           |             | 3.7's default) or 3 (Perlin's improved)     |
 * | transform       | transform | []          | where the pattern sits in the world: the    |
 * |                 |           |             | pigment's and its object's transformations, |
 * |                 |           |             | applied to the pattern in that order        |
 * | normal          | bool      | false       | POV-Ray's normal { } rather than pigment    |
 * |                 |           |             | { }: the pattern bends shading normals      |
 * |                 |           |             | (the classic material's `normal`)           |
 * | bump_size       | float     | 0.5         | normal: the amount after the pattern        |
 * | accuracy        | float     | 0.02        | normal: the step of a slope pattern's       |
 * |                 |           |             | numerical gradient                          |
 * | slope_map       | float[]   | []          | normal: slope_map, 3 numbers an entry       |
 * |                 |           |             | [value, height, slope], values ascending;   |
 * |                 |           |             | [] for the value itself                     |
 * | uv_mapping      | bool      | false       | POV-Ray's uv_mapping: the pattern is looked |
 * |                 |           |             | up at (u, v, 0) placed by `transform`,      |
 * |                 |           |             | not at the hit's position                   |
 *
 * A solid texture: it is evaluated at the hit's position in the pattern's own space (the
 * inverse of `transform` applied to the world-space point, as POV-Ray evaluates a pigment), and
 * ignores uv unless `uv_mapping`, where the point is (u, v, 0) through the inverse of
 * `transform` alone (POV-Ray's uv_mapping). The value follows POV-Ray 3.7 step for step: the
 * turbulence warp (except for marble and wood, which read turbulence themselves, as agate and the
 * spirals also do), the pattern's formula, frequency and phase (wrapped by 1.00001, as POV-Ray
 * does), the wave, then the colour map, interpolated between its two entries around the value. The
 * noise patterns use POV-Ray's own noise tables, regenerated by the algorithms that made them, so
 * images match POV-Ray's to rounding. Filter and transmit come back in Rgba::filter and
 * Rgba::transmit (alpha is 1). Point-sampled: patterns are not filtered over the footprint, as in
 * POV-Ray.
 *
 * With `normal`, perturbNormal() bends a shading normal as POV-Ray 3.7's Perturb_Normal does:
 * the normal is taken into the pattern's space (by the transpose of the pattern's placement)
 * and normalised; bumps adds bump_size times DNoise at the warped point, dents the same scaled
 * by noise cubed, wrinkles ten octaves of DNoise's absolute values, ripples and waves the
 * radial slopes of their ten wave sources; every other pattern is a slope pattern, its value
 * (after frequency, phase and wave) taken at four points of a tetrahedron `accuracy` around
 * the warped point and summed along the tetrahedron's directions, times -5 bump_size (0.02 /
 * accuracy), POV-Ray's own factors; a slope_map maps each of the four values first, to the
 * Hermite cubic through the heights and slopes of the two entries around it (the entry's own
 * height at or beyond the ends). The normal is normalised and taken back to render space.
 * bump_size and accuracy are rounded to single precision, as POV-Ray stores them.
 */
#include "pattern/colour_map.h"
#include "pattern/patterns.h"

#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace pov = glint::povray;
using glint::Vec3d;

// POV-Ray stores these modifiers in single precision; the pattern must round them as it does.
double single(double x) {
    return double(float(x));
}

class Pattern final : public glint::Texture {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto t = std::make_unique<Pattern>();
        pov::Pattern& p = t->pattern_;
        std::string name = params.getString("pattern");
        auto type = pov::patternByName(name);
        if (!type)
            params.error("pattern",
                         "unknown pattern \"" + name + "\" (known: " + pov::patternNames() + ")");
        p.type = *type;
        bool block = pov::isBlockPattern(p.type);

        auto finite = [&](const char* key, double v) {
            if (!std::isfinite(v)) params.error(key, "must be finite");
            return v;
        };
        auto positive = [&](const char* key, const Vec3d& v) {
            if (!(v.x > 0 && v.y > 0 && v.z > 0) || !std::isfinite(v.x + v.y + v.z))
                params.error(key, "needs three positive finite numbers");
            return v;
        };

        p.gradient = params.getVec3d("gradient");
        double g = glint::length(p.gradient);
        if (!(g > 0) || !std::isfinite(g)) params.error("gradient", "must be a nonzero vector");
        p.gradient = p.gradient / g;
        p.arms = int(finite("arms", params.getDouble("arms")));
        p.brickSize = positive("brick_size", params.getVec3d("brick_size"));
        p.mortar = single(finite("mortar", params.getDouble("mortar")));
        if (p.mortar < 0) params.error("mortar", "must not be negative");
        p.agateTurb = single(finite("agate_turb", params.getDouble("agate_turb")));
        p.crackleMetric = finite("metric", params.getDouble("metric"));
        if (!(p.crackleMetric > 0)) params.error("metric", "must be positive");
        p.crackleOffset = finite("offset", params.getDouble("offset"));
        p.crackleForm = params.getVec3d("form");
        p.crackleSolid = params.getBool("solid");

        pov::Turbulence& turb = p.turbulence;
        turb.amount = params.getVec3d("turbulence");
        turb.octaves = params.getInt("octaves");
        if (turb.octaves < 1 || turb.octaves > 10)
            params.error("octaves", "must be from 1 to 10 (POV-Ray clamps it to that range)");
        turb.omega = single(finite("omega", params.getDouble("omega")));
        turb.lambda = single(finite("lambda", params.getDouble("lambda")));
        // Agate always has a turbulence warp (POV-Ray adds one): it reads its octaves.
        p.hasTurbulence = turb.given() || p.type == pov::PatternType::Agate;

        p.noiseGenerator = params.getInt("noise_generator");
        if (p.noiseGenerator < 1 || p.noiseGenerator > 3)
            params.error("noise_generator", "must be 1, 2 or 3");
        // POV-Ray parses the block patterns with frequency 0, which a later `frequency` changes.
        p.frequency = single(finite("frequency", params.getDouble("frequency")));
        if (block && !params.given("frequency")) p.frequency = 0;
        p.phase = single(finite("phase", params.getDouble("phase")));
        p.exponent = single(finite("exponent", params.getDouble("exponent")));
        std::string wave = params.getString("wave");
        if (wave.empty()) {
            bool triangle =
                p.type == pov::PatternType::Marble || p.type == pov::PatternType::Wood ||
                p.type == pov::PatternType::Spiral1 || p.type == pov::PatternType::Spiral2;
            p.wave = triangle ? pov::Wave::Triangle : pov::Wave::Ramp;
        } else if (auto w = pov::waveByName(wave)) {
            p.wave = *w;
        } else {
            params.error("wave", "must be ramp, triangle, sine, scallop, cubic or poly, not \"" +
                                     wave + "\"");
        }

        t->map_ = block ? blockColours(params, p.type) : colourMap(params, name);
        t->patternFromRender_ =
            params.getTransform("transform").inverse() * params.renderFromWorld().inverse();
        t->renderFromPattern_ = t->patternFromRender_.inverse();
        t->patternFromUv_ = params.getTransform("transform").inverse();
        t->uvMapping_ = params.getBool("uv_mapping");
        if (t->uvMapping_ && params.getBool("normal"))
            params.error("uv_mapping", "is for pigment patterns, not normals");
        t->normal_ = params.getBool("normal");
        t->bumpSize_ = single(finite("bump_size", params.getDouble("bump_size")));
        t->accuracy_ = single(finite("accuracy", params.getDouble("accuracy")));
        if (!(t->accuracy_ > 0)) params.error("accuracy", "must be positive");
        std::vector<float> sm = params.getFloats("slope_map");
        if (sm.size() % 3 != 0)
            params.error("slope_map", "needs 3 numbers an entry (value, height, slope), got " +
                                          std::to_string(sm.size()));
        for (size_t i = 0; i < sm.size(); i += 3) {
            if (!std::isfinite(sm[i] + sm[i + 1] + sm[i + 2]))
                params.error("slope_map", "must be finite");
            if (i > 0 && sm[i] < sm[i - 3])
                params.error("slope_map", "entry " + std::to_string(i / 3 + 1) +
                                              "'s value is below the one before it: values "
                                              "must be in ascending order");
            t->slopeMap_.push_back({sm[i], double(sm[i + 1]), double(sm[i + 2])});
        }
        if (!t->normal_)
            for (const char* key : {"bump_size", "accuracy", "slope_map"})
                if (params.given(key))
                    params.error(key, "is for normal patterns (set \"normal\": true)");
        return t.release();
    }

    glint::Rgba eval(const glint::TextureQuery& q) const override {
        Vec3d p = uvMapping_ ? patternFromUv_.point(Vec3d{q.uv.x, q.uv.y, 0})
                             : patternFromRender_.point(Vec3d(q.p));
        pov::Rgbft c = map_.at(pattern_.value(p));
        return {glint::Colour(float(c.r), float(c.g), float(c.b)), 1, float(c.f), float(c.t)};
    }

    glint::Vec3f perturbNormal(const glint::TextureQuery& q, const glint::Vec3f& n) const override {
        if (!normal_) return n;
        Vec3d p = patternFromRender_.point(Vec3d(q.p));
        // POV-Ray's Warp_Normal: normals go into the pattern's space by the transpose of its
        // placement, which is the inverse transpose of patternFromRender.
        Vec3d m = glint::normalize(patternFromRender_.normal(glint::normalize(Vec3d(n))));
        m = m + bend(pattern_.warp(p));
        Vec3d out = glint::normalize(renderFromPattern_.normal(glint::normalize(m)));
        if (!std::isfinite(out.x + out.y + out.z)) return n;
        return glint::Vec3f(out);
    }

  private:
    // What Perturb_Normal adds to the unit normal in pattern space at the warped point w.
    Vec3d bend(const Vec3d& w) const {
        const pov::Pattern& pat = pattern_;
        switch (pat.type) {
            case pov::PatternType::Bumps:
                return pov::dnoise(w) * bumpSize_;
            case pov::PatternType::Dents: {
                double v = pov::noise(w, pat.noiseGenerator);
                return pov::dnoise(w) * (v * v * v * bumpSize_);
            }
            case pov::PatternType::Wrinkles: {
                Vec3d sum{0, 0, 0};
                double scale = 1.0;
                for (int i = 0; i < 10; scale *= 2.0, ++i) {
                    Vec3d d = pov::dnoise(w * scale);
                    sum.x += std::abs(d.x / scale);
                    sum.y += std::abs(d.y / scale);
                    sum.z += std::abs(d.z / scale);
                }
                return sum * bumpSize_;
            }
            case pov::PatternType::Ripples:
            case pov::PatternType::Waves: {
                const pov::WaveSources& src = pov::waveSources();
                bool waves = pat.type == pov::PatternType::Waves;
                Vec3d sum{0, 0, 0};
                for (int i = 0; i < 10; ++i) {
                    Vec3d d = w - src.source[i];
                    double len = glint::length(d);
                    if (len == 0.0) len = 1.0;
                    double f = waves ? pat.frequency * src.frequency[i] : pat.frequency;
                    double s = pov::cycloidal(len * f + pat.phase) * bumpSize_;
                    if (waves) s /= src.frequency[i];
                    sum = sum + d * (s / (len * 10.0));
                }
                return sum;
            }
            default:
                return slope(w);
        }
    }

    // POV-Ray's numerical gradient of a pattern's value: four samples on a regular
    // tetrahedron `accuracy` around w, weighted by their directions, with POV-Ray's factors
    // (-5, and 0.02 / accuracy so that the bump's depth does not depend on the step).
    Vec3d slope(const Vec3d& w) const {
        static constexpr Vec3d kPyramid[4] = {{0.942809041, -0.333333333, 0.0},
                                              {-0.471404521, -0.333333333, 0.816496581},
                                              {-0.471404521, -0.333333333, -0.816496581},
                                              {0.0, 1.0, 0.0}};
        double amount = bumpSize_ * -5.0 * (0.02 / accuracy_);
        Vec3d sum{0, 0, 0};
        for (const Vec3d& dir : kPyramid)
            sum = sum + dir * (slopeMapped(pattern_.valueAt(w + dir * accuracy_)) * amount);
        return sum;
    }

    // POV-Ray's Do_Slope_Map: the value itself without a map; else the entries around it
    // (searched as a colour map is), and the Hermite cubic of their heights and slopes at the
    // value's fraction of the way between them.
    double slopeMapped(double value) const {
        if (slopeMap_.empty()) return value;
        const SlopeEntry *prev, *cur;
        pov::mapNeighbours(slopeMap_, value, &prev, &cur);
        if (prev == cur) return cur->height;
        double t = (value - prev->value) / (cur->value - prev->value);
        double tt = t * t, ttt = tt * t;
        // In POV-Ray's order of operations, so that it rounds the same.
        double rv = ttt * (prev->slope + cur->slope + 2.0 * (prev->height - cur->height));
        rv += -tt * (2.0 * prev->slope + cur->slope + 3.0 * (prev->height - cur->height));
        rv += t * prev->slope + prev->height;
        return rv;
    }

    static pov::ColourMap colourMap(const glint::ParamDict& params, const std::string& name) {
        if (params.given("colours"))
            params.error("colours", "is for the block patterns (checker, hexagon, brick); " + name +
                                        " takes colour_map");
        std::vector<float> v = params.getFloats("colour_map");
        if (v.empty()) return pov::ColourMap::defaultFor(*pov::patternByName(name));
        if (v.size() % 6 != 0)
            params.error("colour_map",
                         "needs 6 numbers an entry (value, r, g, b, filter, "
                         "transmit), got " +
                             std::to_string(v.size()));
        std::vector<pov::MapEntry> entries;
        for (size_t i = 0; i < v.size(); i += 6) {
            for (size_t k = 0; k < 6; ++k)
                if (!std::isfinite(v[i + k])) params.error("colour_map", "must be finite");
            if (!entries.empty() && v[i] < entries.back().value)
                params.error("colour_map", "entry " + std::to_string(i / 6 + 1) +
                                               "'s value is below the one before it: values "
                                               "must be in ascending order");
            entries.push_back({v[i], {v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5]}});
        }
        return pov::ColourMap(std::move(entries));
    }

    // The block patterns' colours become a map with entries at 0, 1 (and 2): the values the
    // patterns take, each one exactly on its entry.
    static pov::ColourMap blockColours(const glint::ParamDict& params, pov::PatternType type) {
        if (params.given("colour_map"))
            params.error("colour_map", "block patterns (checker, hexagon, brick) take colours");
        size_t count = type == pov::PatternType::Hexagon ? 3 : 2;
        std::vector<float> v = params.getFloats("colours");
        if (v.size() % 5 != 0 || v.size() > 5 * count)
            params.error("colours", "needs up to " + std::to_string(count) +
                                        " colours of 5 numbers (r, g, b, filter, transmit), "
                                        "got " +
                                        std::to_string(v.size()) + " numbers");
        pov::ColourMap defaults = pov::ColourMap::defaultFor(type);
        std::vector<pov::MapEntry> entries;
        for (size_t i = 0; i < count; ++i) {
            double value = double(i);
            if (5 * i < v.size()) {
                const float* c = &v[5 * i];
                for (size_t k = 0; k < 5; ++k)
                    if (!std::isfinite(c[k])) params.error("colours", "must be finite");
                entries.push_back({value, {c[0], c[1], c[2], c[3], c[4]}});
            } else {
                entries.push_back({value, defaults.at(value)});
            }
        }
        return pov::ColourMap(std::move(entries));
    }

    pov::Pattern pattern_;
    pov::ColourMap map_;
    glint::Transform patternFromRender_, renderFromPattern_, patternFromUv_;
    bool uvMapping_ = false;
    bool normal_ = false;
    double bumpSize_ = 0.5, accuracy_ = 0.02;
    struct SlopeEntry {
        double value, height, slope;
    };
    std::vector<SlopeEntry> slopeMap_;
};

constexpr glint::ParamSpec kParams[] = {
    {"pattern", glint::ParamType::String, nullptr,
     "POV-Ray's pattern keyword (checker, hexagon, brick, gradient, radial, onion, spiral1, "
     "spiral2, leopard, marble, wood, agate, granite, bozo, spotted, wrinkles, crackle, bumps, "
     "dents, ripples, waves)"},
    {"colour_map", glint::ParamType::FloatArray, "[]",
     "entries [value, r, g, b, filter, transmit], ascending; [] for POV-Ray's default map"},
    {"colours", glint::ParamType::FloatArray, "[]",
     "block patterns: up to 2 (hexagon 3) colours [r, g, b, filter, transmit]"},
    {"gradient", glint::ParamType::Vec3, "[0, 1, 0]", "gradient: direction (normalised)"},
    {"arms", glint::ParamType::Float, "0", "spiral1, spiral2: number of arms (truncated)"},
    {"brick_size", glint::ParamType::Vec3, "[8, 3, 4.5]", "brick: the brick's size"},
    {"mortar", glint::ParamType::Float, "0.5", "brick: the mortar's width"},
    {"agate_turb", glint::ParamType::Float, "1", "agate: the scale of its turbulence"},
    {"metric", glint::ParamType::Float, "2", "crackle: the distance metric's exponent"},
    {"offset", glint::ParamType::Float, "0", "crackle: added to every distance"},
    {"form", glint::ParamType::Vec3, "[-1, 1, 0]", "crackle: weights of the 3 nearest distances"},
    {"solid", glint::ParamType::Bool, "false", "crackle: one noise value per cell"},
    {"turbulence", glint::ParamType::Vec3, "[0, 0, 0]", "turbulence warp strength per axis"},
    {"octaves", glint::ParamType::Int, "6", "turbulence octaves, 1 to 10"},
    {"omega", glint::ParamType::Float, "0.5", "each octave's amplitude over the last's"},
    {"lambda", glint::ParamType::Float, "2", "each octave's frequency over the last's"},
    {"frequency", glint::ParamType::Float, "1",
     "times the value before the map (block patterns: 0 unless given)"},
    {"phase", glint::ParamType::Float, "0", "added to the value after frequency"},
    {"wave", glint::ParamType::String, "\"\"",
     "ramp, triangle, sine, scallop, cubic, poly; \"\" for the pattern's own"},
    {"exponent", glint::ParamType::Float, "1", "poly wave: the exponent"},
    {"noise_generator", glint::ParamType::Int, "2", "1 original, 2 range-corrected, 3 Perlin"},
    {"transform", glint::ParamType::Transform, "[]",
     "world from pattern space: the pigment's and object's transformations"},
    {"normal", glint::ParamType::Bool, "false",
     "POV-Ray's normal { }: bends shading normals (classic's normal)"},
    {"bump_size", glint::ParamType::Float, "0.5", "normal: the amount after the pattern"},
    {"accuracy", glint::ParamType::Float, "0.02", "normal: a slope pattern's gradient step"},
    {"slope_map", glint::ParamType::FloatArray, "[]",
     "normal: entries [value, height, slope], ascending; [] for the value itself"},
    {"uv_mapping", glint::ParamType::Bool, "false",
     "POV-Ray's uv_mapping: looked up at (u, v, 0) placed by transform"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Texture, "pattern", "POV-Ray 3.7 pigment patterns with its noise",
             kParams, Pattern::create)
