// SPDX-License-Identifier: Apache-2.0
/**
 * orthographic — parallel projection.
 *
 * | parameter | type  | default    | meaning                                   |
 * |-----------|-------|------------|-------------------------------------------|
 * | position  | vec3  | [0, 0, 0]  | centre of the image plane                 |
 * | look_at   | vec3  | [0, 0, -1] | point the camera looks at                 |
 * | up        | vec3  | [0, 1, 0]  | up direction                              |
 * | height    | float | 2          | height of the view in world units (> 0)   |
 */
#include <glint/glint.h>

#include <memory>

namespace {

using glint::Vec3f;

class Orthographic final : public glint::Camera {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto cam = std::make_unique<Orthographic>();
        glint::CameraFrame frame = glint::lookAtFrame(params);
        float height = params.getFloat("height");
        if (!(height > 0)) params.error("height", "must be positive");
        cam->frame_ = frame;
        cam->halfHeight_ = height / 2;
        return cam.release();
    }

    glint::Ray generateRay(glint::Vec2f p, int width, int height) const override {
        float aspect = float(width) / float(height);
        float x = (2 * p.x / float(width) - 1) * aspect * halfHeight_;
        float y = (1 - 2 * p.y / float(height)) * halfHeight_;
        return {frame_.origin + frame_.right * x + frame_.up * y, frame_.forward};
    }

    // Parallel rays: the cone is a cylinder one pixel wide.
    glint::RayCone pixelCone(int, int height) const override {
        return {2 * halfHeight_ / float(height), 0};
    }

  private:
    glint::CameraFrame frame_;
    float halfHeight_ = 1;
};

constexpr glint::ParamSpec kParams[] = {
    {"position", glint::ParamType::Vec3, "[0, 0, 0]", "centre of the image plane"},
    {"look_at", glint::ParamType::Vec3, "[0, 0, -1]", "point the camera looks at"},
    {"up", glint::ParamType::Vec3, "[0, 1, 0]", "up direction"},
    {"height", glint::ParamType::Float, "2", "height of the view in world units"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Camera, "orthographic", "orthographic (parallel) camera", kParams,
             Orthographic::create)
