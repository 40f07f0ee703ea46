// SPDX-License-Identifier: Apache-2.0
/**
 * perspective — pinhole camera.
 *
 * | parameter | type  | default    | meaning                                     |
 * |-----------|-------|------------|---------------------------------------------|
 * | position  | vec3  | [0, 0, 0]  | eye position                                |
 * | look_at   | vec3  | [0, 0, -1] | point the camera looks at                   |
 * | up        | vec3  | [0, 1, 0]  | up direction (need not be orthogonal)       |
 * | fov       | float | 40         | vertical field of view in degrees, (0, 180) |
 *
 * Right-handed: x to the right of the image, y up; the horizontal field follows the aspect ratio.
 */
#include <glint/glint.h>

#include <cmath>
#include <memory>

namespace {

using glint::Vec3f;

class Perspective final : public glint::Camera {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto cam = std::make_unique<Perspective>();
        glint::CameraFrame frame = glint::lookAtFrame(params);
        float fov = params.getFloat("fov");
        if (!(fov > 0 && fov < 180)) params.error("fov", "must be between 0 and 180 degrees");
        cam->frame_ = frame;
        cam->tanHalf_ = std::tan(glint::radians(fov) / 2);
        return cam.release();
    }

    glint::Ray generateRay(glint::Vec2f p, int width, int height) const override {
        float aspect = float(width) / float(height);
        float x = (2 * p.x / float(width) - 1) * aspect * tanHalf_;
        float y = (1 - 2 * p.y / float(height)) * tanHalf_;
        return {frame_.origin, glint::normalize(frame_.forward + frame_.right * x + frame_.up * y)};
    }

    // A pixel at the image centre subtends 2 tan(fov / 2) / height radians.
    glint::RayCone pixelCone(int, int height) const override {
        return {0, 2 * tanHalf_ / float(height)};
    }

  private:
    glint::CameraFrame frame_;
    float tanHalf_ = 0;
};

constexpr glint::ParamSpec kParams[] = {
    {"position", glint::ParamType::Vec3, "[0, 0, 0]", "eye position"},
    {"look_at", glint::ParamType::Vec3, "[0, 0, -1]", "point the camera looks at"},
    {"up", glint::ParamType::Vec3, "[0, 1, 0]", "up direction"},
    {"fov", glint::ParamType::Float, "40", "vertical field of view in degrees"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Camera, "perspective", "pinhole perspective camera", kParams,
             Perspective::create)
