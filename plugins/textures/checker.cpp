// SPDX-License-Identifier: Apache-2.0
/**
 * checker — a checkerboard of two colours, over uv or in space.
 *
 * | parameter | type   | default         | meaning                                       |
 * |-----------|--------|-----------------|-----------------------------------------------|
 * | colour_a  | colour | [1, 1, 1]       | the square at the origin                      |
 * | colour_b  | colour | [0, 0, 0]       | its neighbours                                |
 * | scale     | float  | 8               | squares per unit of u and v (or of world      |
 * |           |        |                 | length, for "solid"), > 0                     |
 * | mapping   | string | "uv"            | "uv": squares of the surface's texture        |
 * |           |        |                 | coordinates; "solid": cubes of world space    |
 *
 * Over uv the board is filtered exactly: the value is the average of the board over a box as
 * wide as the lookup's footprint (pbrt-v3's closed-form filtered checkerboard, from the integral
 * of the square wave), so a board receding to the horizon fades to the mean of its colours
 * instead of aliasing. Solid boards are point-sampled.
 */
#include <glint/glint.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace {

using glint::Colour;

class Checker final : public glint::Texture {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto t = std::make_unique<Checker>();
        t->a_ = params.getColour("colour_a");
        t->b_ = params.getColour("colour_b");
        t->scale_ = params.getFloat("scale");
        if (!(t->scale_ > 0) || !std::isfinite(t->scale_))
            params.error("scale", "must be positive and finite");
        std::string mapping = params.getString("mapping");
        if (mapping == "solid")
            t->solid_ = true;
        else if (mapping != "uv")
            params.error("mapping", "must be \"uv\" or \"solid\", not \"" + mapping + "\"");
        // Solid boards are fixed in the world, not in render space (which follows the camera).
        t->worldFromRender_ = params.renderFromWorld().inverse();
        return t.release();
    }

    glint::Rgba eval(const glint::TextureQuery& q) const override {
        if (solid_) {
            glint::Vec3d p = worldFromRender_.point(glint::Vec3d(q.p)) * double(scale_);
            auto parity =
                int64_t(std::floor(p.x)) + int64_t(std::floor(p.y)) + int64_t(std::floor(p.z));
            return {parity % 2 == 0 ? a_ : b_, 1};
        }
        float s = q.uv.x * scale_, t = q.uv.y * scale_;
        // Half-widths of the box filter: the footprint's extent along each axis.
        float ds = std::max(std::abs(q.duvdx.x), std::abs(q.duvdy.x)) * scale_;
        float dt = std::max(std::abs(q.duvdx.y), std::abs(q.duvdy.y)) * scale_;
        float s0 = s - ds, s1 = s + ds, t0 = t - dt, t1 = t + dt;
        if (std::floor(s0) == std::floor(s1) && std::floor(t0) == std::floor(t1)) {
            auto parity = int64_t(std::floor(s)) + int64_t(std::floor(t));
            return {parity % 2 == 0 ? a_ : b_, 1};
        }
        // The fraction of [x0, x1] on which the square wave (0 on [0, 1), 1 on [1, 2)) is 1.
        auto ones = [](double x0, double x1) {
            auto integral = [](double x) {
                double half = std::floor(x / 2);
                return half + 2 * std::max(x / 2 - half - 0.5, 0.0);
            };
            return (integral(x1) - integral(x0)) / (x1 - x0);
        };
        double fs = ds > 0 ? ones(s0, s1) : std::fmod(std::floor(s), 2.0) != 0;
        double ft = dt > 0 ? ones(t0, t1) : std::fmod(std::floor(t), 2.0) != 0;
        // Colour b where exactly one of the two square waves is 1.
        float wb = float(fs + ft - 2 * fs * ft);
        return {a_ * (1 - wb) + b_ * wb, 1};
    }

  private:
    Colour a_, b_;
    float scale_ = 8;
    bool solid_ = false;
    glint::Transform worldFromRender_;
};

constexpr glint::ParamSpec kParams[] = {
    {"colour_a", glint::ParamType::Colour, "[1, 1, 1]", "the square at the origin"},
    {"colour_b", glint::ParamType::Colour, "[0, 0, 0]", "its neighbours"},
    {"scale", glint::ParamType::Float, "8", "squares per unit of u and v (or of length), > 0"},
    {"mapping", glint::ParamType::String, "\"uv\"", "\"uv\" or \"solid\" (cubes of world space)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Texture, "checker", "a checkerboard, filtered over uv", kParams,
             Checker::create)
