// SPDX-License-Identifier: Apache-2.0
/**
 * constant — the same value everywhere.
 *
 * | parameter | type   | default   | meaning                         |
 * |-----------|--------|-----------|---------------------------------|
 * | value     | colour | [1, 1, 1] | the colour, scene-linear        |
 * | alpha     | float  | 1         | coverage, 0..1                  |
 *
 * Mostly for tests and for scenes that want a texture slot filled with a plain value; a
 * material's own colour parameter is cheaper.
 */
#include <glint/glint.h>

#include <memory>

namespace {

class Constant final : public glint::Texture {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto t = std::make_unique<Constant>();
        t->value_.rgb = params.getColour("value");
        t->value_.a = params.getFloat("alpha");
        if (!(t->value_.a >= 0 && t->value_.a <= 1)) params.error("alpha", "must be from 0 to 1");
        return t.release();
    }
    glint::Rgba eval(const glint::TextureQuery&) const override { return value_; }

  private:
    glint::Rgba value_;
};

constexpr glint::ParamSpec kParams[] = {
    {"value", glint::ParamType::Colour, "[1, 1, 1]", "the colour, scene-linear"},
    {"alpha", glint::ParamType::Float, "1", "coverage, 0..1"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Texture, "constant", "the same colour everywhere", kParams,
             Constant::create)
