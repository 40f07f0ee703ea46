// SPDX-License-Identifier: Apache-2.0
/**
 * blend — materials blended by a texture across a surface: POV-Ray's texture_map (and a
 * pattern followed by textures, `checker texture { } texture { }`).
 *
 * | parameter | type        | default  | meaning                                          |
 * |-----------|-------------|----------|--------------------------------------------------|
 * | materials | reference[] | required | the blended materials, each named before this    |
 * |           |             |          | one; 1 to 256 of them                            |
 * | index     | texture     | required | its red channel r at a hit picks the blend:      |
 * |           |             |          | materials floor(r) and floor(r) + 1, weighted    |
 * |           |             |          | 1 - frac(r) and frac(r)                          |
 *
 * `index` is clamped to 0 .. n - 1; a whole number is one material alone. The POV importer gives
 * a `pattern` texture whose colour_map maps each texture_map value to its entry's index, so the
 * pattern's own colour-map lookup (POV-Ray's Search_Blend_Map: the entries around the value,
 * an entry equal to it alone, the first below the first and the last above the last) picks and
 * weighs the entries exactly as POV-Ray does.
 *
 * The materials may be of any kind with a classic finish, `layered` and `blend` ones included.
 * The Whitted integrator shades each material that weighs in as if it were alone, its own
 * mirror and refracted rays and its own normal included, and adds them by their weights, as
 * POV-Ray blends the fully lit textures of a texture_map; each is traced with the whole ray's
 * weight, as POV-Ray's are. A shadow ray keeps the blend of what each lets through. The path
 * tracer sees the mixture of the two materials' BSDFs by the same weights, in the shading frame
 * of the one that weighs more (which also gives the shading normal and classic()).
 */
#include "common/mix_material.h"

#include <glint/glint.h>

#include <cmath>
#include <memory>

namespace {

namespace gm = glint::materials;
using glint::Colour;
using glint::SurfaceHit;
using glint::Vec3f;

class Blend final : public gm::MixMaterial {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto m = std::make_unique<Blend>();
        m->readParts(params, "materials", 256);
        m->index_ = params.getTexture("index");
        for (const glint::Material* p : m->parts_)
            m->transmits_ = m->transmits_ || p->mayTransmit();
        return m.release();
    }

    glint::ClassicFinish classic(const SurfaceHit& hit) const override {
        return classic_[heaviest(hit)]->classic(hit);
    }

    void classicLayers(const SurfaceHit& hit, const Vec3f& unbent, float weight,
                       glint::ClassicLayers* out) const override {
        for (const gm::Shares::Share& s : shares(hit)) {
            SurfaceHit h = preparedFor(s.part, hit, unbent);
            classic_[s.part]->classicLayers(h, unbent, weight * s.weight, out);
        }
    }

    void perturbShading(SurfaceHit* hit) const override {
        parts_[heaviest(*hit)]->perturbShading(hit);
    }

    Colour shadowTransmission(const SurfaceHit& hit) const override {
        Colour t;
        for (const gm::Shares::Share& s : shares(hit))
            t += parts_[s.part]->shadowTransmission(hit) * s.weight;
        return t;
    }
    bool mayTransmit() const override { return transmits_; }

  private:
    gm::Shares shares(const SurfaceHit& hit) const override {
        float r = index_->eval(hit.textureQuery()).rgb.r;
        auto last = float(parts_.size() - 1);
        // NaN picks the first material.
        r = r > 0 ? std::min(r, last) : 0.f;
        float k = std::floor(r);
        float f = r - k;
        gm::Shares s;
        s.add(uint32_t(k), 1 - f);
        if (f > 0) s.add(uint32_t(k) + 1, f);
        return s;
    }

    uint32_t heaviest(const SurfaceHit& hit) const {
        gm::Shares s = shares(hit);
        if (s.count == 2 && s.items[1].weight > s.items[0].weight) return s.items[1].part;
        return s.count ? s.items[0].part : 0;
    }

    const glint::Texture* index_ = nullptr;  // owned by the scene
    bool transmits_ = false;
};

constexpr glint::ParamSpec kParams[] = {
    {"materials", glint::ParamType::ReferenceArray, nullptr,
     "the blended materials, each named before this one"},
    {"index", glint::ParamType::Texture, nullptr,
     "red channel r: materials floor(r) and floor(r) + 1, weighted 1 - frac(r), frac(r)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Material, "blend", "POV-Ray texture_map: materials blended by a texture",
             kParams, Blend::create)
