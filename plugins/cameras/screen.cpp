// SPDX-License-Identifier: Apache-2.0
/**
 * screen — a camera given by its image plane's vectors (POV-Ray's camera model).
 *
 * | parameter      | type   | default        | meaning                                        |
 * |----------------|--------|----------------|------------------------------------------------|
 * | position       | vec3   | [0, 0, 0]      | eye (perspective) or image centre (orthographic) |
 * | direction      | vec3   | [0, 0, -1]     | from the eye to the image plane's centre       |
 * | right          | vec3   | [1.333, 0, 0]  | the image's full width, left to right          |
 * | up             | vec3   | [0, 1, 0]      | the image's full height, bottom to top         |
 * | projection     | string | "perspective"  | one of the projections below                   |
 * | angle          | float  | 90             | degrees: the non-planar projections' angle     |
 * | vertical_angle | float  | 0              | degrees: the spherical projection's vertical one (0:
 * half of angle) |
 *
 * A pixel's ray goes through position + direction + x right + y up, with x and y from -1/2 to
 * 1/2 across the image: the vectors' lengths fix the field of view and the aspect ratio, which
 * is not adapted to the image's (POV-Ray's rule: a scene that wants square pixels says
 * `right x*image_width/image_height`). The orthographic projection shifts the origin by
 * x right + y up instead and looks along direction. The POV-Ray importer fills these from
 * location, look_at, sky, angle, right, up and direction.
 *
 * The other projections are POV-Ray 3.7's (its tracepixel.cpp), each with x and y as above and
 * a = angle in radians. `fisheye`: within the circle |(2 x |right|, 2 y |up|)| <= 1, the ray
 * leaves direction by the radius times a / 2 towards that point; outside it the camera sees
 * nothing (a black, transparent sample). `omnimax`: POV-Ray's dome lens (angle unused).
 * `ultra_wide_angle`: the ray turns by x a towards right and by
 * y a |up|/|right| towards up. `panoramic` (Graphics Gems III): longitude (1/2 - x) pi and
 * latitude y pi, the ray cos(lon) right + tan(lat) up + sin(lon) direction. `cylinder_1`: the
 * ray turns by x a about up and rises by y |up|; `cylinder_2` turns by y a about right and moves
 * by x |right|; `cylinder_3` and `cylinder_4` are the same with the rise (the move) applied to
 * the origin instead, parallel rays along the axis. `spherical`: longitude x angle and latitude
 * y vertical_angle about up and right. All but perspective, orthographic, panoramic and
 * spherical use the vectors' directions only, as POV-Ray does.
 */
#include <glint/glint.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using glint::Vec3f;

enum class Projection {
    Perspective,
    Orthographic,
    Fisheye,
    Omnimax,
    UltraWideAngle,
    Panoramic,
    Cylinder1,
    Cylinder2,
    Cylinder3,
    Cylinder4,
    Spherical
};

constexpr struct {
    const char* name;
    Projection projection;
} kProjections[] = {{"perspective", Projection::Perspective},
                    {"orthographic", Projection::Orthographic},
                    {"fisheye", Projection::Fisheye},
                    {"omnimax", Projection::Omnimax},
                    {"ultra_wide_angle", Projection::UltraWideAngle},
                    {"panoramic", Projection::Panoramic},
                    {"cylinder_1", Projection::Cylinder1},
                    {"cylinder_2", Projection::Cylinder2},
                    {"cylinder_3", Projection::Cylinder3},
                    {"cylinder_4", Projection::Cylinder4},
                    {"spherical", Projection::Spherical}};

constexpr float kDegrees = glint::kPi / 180;
// POV-Ray's omnimax lens: the widest image its circle fills (wider ones shift it down), and
// the odd polynomial from radius on the image to the angle off the axis.
constexpr float kOmnimaxWidest = 1.283458f;
constexpr float kOmnimaxLens[3] = {1.411269f, -0.09439f, 0.25674f};

// v turned by `angle` about the unit `axis` (Rodrigues).
Vec3f rotated(const Vec3f& v, const Vec3f& axis, float angle) {
    float c = std::cos(angle), s = std::sin(angle);
    return v * c + glint::cross(axis, v) * s + axis * (glint::dot(axis, v) * (1 - c));
}

class Screen final : public glint::Camera {
  public:
    static glint::Object* create(const glint::ParamDict& params, const glint::FileLoc&) {
        auto cam = std::make_unique<Screen>();
        cam->origin_ = params.getRenderPoint("position");
        cam->direction_ = params.getRenderVector("direction");
        cam->right_ = params.getRenderVector("right");
        cam->up_ = params.getRenderVector("up");
        std::string projection = params.getString("projection");
        bool known = false;
        for (const auto& p : kProjections)
            if (projection == p.name) {
                cam->projection_ = p.projection;
                known = true;
            }
        if (!known) {
            std::string names;
            for (const auto& p : kProjections)
                names += std::string(names.empty() ? "" : ", ") + p.name;
            params.error("projection", "must be one of " + names + ", not \"" + projection + "\"");
        }
        float angle = params.getFloat("angle"), vertical = params.getFloat("vertical_angle");
        if (!(angle > 0) || !std::isfinite(angle)) params.error("angle", "must be positive");
        if (!(vertical >= 0) || !std::isfinite(vertical))
            params.error("vertical_angle", "must be positive, or 0 for half of angle");
        cam->angle_ = angle * kDegrees;
        cam->verticalAngle_ = (vertical > 0 ? vertical : angle / 2) * kDegrees;
        for (const char* name : {"direction", "right", "up"}) {
            Vec3f v = params.getRenderVector(name);
            if (!(glint::length(v) > 0) || !std::isfinite(glint::length(v)))
                params.error(name, "must be a non-zero, finite vector");
        }
        if (!(glint::length(glint::cross(cam->right_, cam->up_)) > 0))
            params.error("up", "must not be parallel to right");
        cam->rightUnit_ = glint::normalize(cam->right_);
        cam->upUnit_ = glint::normalize(cam->up_);
        cam->directionUnit_ = glint::normalize(cam->direction_);
        cam->rightLength_ = glint::length(cam->right_);
        cam->upLength_ = glint::length(cam->up_);
        return cam.release();
    }

    glint::Ray generateRay(glint::Vec2f p, int width, int height) const override {
        float x = p.x / float(width) - 0.5f, y = 0.5f - p.y / float(height);
        const Vec3f &r = rightUnit_, &u = upUnit_, &d = directionUnit_;
        switch (projection_) {
            case Projection::Perspective:
                return {origin_, glint::normalize(direction_ + right_ * x + up_ * y)};
            case Projection::Orthographic:
                return {origin_ + right_ * x + up_ * y, d};
            case Projection::Fisheye: {
                // Within the circle of radius 1 over |right| x |up|, the ray leaves the axis by
                // half the angle at the rim.
                float fx = 2 * x * rightLength_, fy = 2 * y * upLength_;
                float rad = std::hypot(fx, fy);
                if (rad > 1) return {origin_, {}};
                return {origin_, radial(fx, fy, rad, rad * angle_ / 2)};
            }
            case Projection::Omnimax: {
                // POV-Ray's model of the dome projection: the circle fitted to the image
                // (shifted down and widened for images wider than 1.283458 : 1), an odd
                // polynomial from radius to the angle off the axis, and nothing below 45
                // degrees under the axis.
                float fx = 2 * x, fy = 2 * y, aspect = rightLength_ / upLength_;
                if (aspect > kOmnimaxWidest) {
                    fx *= aspect / kOmnimaxWidest;
                    fy = (fy - 1) / kOmnimaxWidest + 1;
                } else if (aspect > 1) {
                    fy = (fy - 1) / aspect + 1;
                } else {
                    fy /= aspect;
                }
                float rad = std::hypot(fx, fy);
                if (rad > 1) return {origin_, {}};
                float r3 = rad * rad * rad;
                float off =
                    kOmnimaxLens[0] * rad + kOmnimaxLens[1] * r3 + kOmnimaxLens[2] * r3 * rad * rad;
                float sinUp = rad > 0 ? fy / rad : 0;
                if (sinUp * std::sin(off) < -std::cos(off)) return {origin_, {}};
                return {origin_, radial(fx, fy, rad, off)};
            }
            case Projection::UltraWideAngle: {
                float h = x * angle_, v = y * angle_ * upLength_ / rightLength_;
                return {origin_, glint::normalize(r * std::sin(h) + u * std::sin(v) +
                                                  d * (std::cos(h) * std::cos(v)))};
            }
            case Projection::Panoramic: {
                // POV-Ray's x runs 0 to 1 and y -1 to 1 here; at the poles tan(lat) is up.
                // The top row's edge is the pole itself, where float pi / 2 would put tan on
                // the wrong side of its pole.
                if (std::abs(y) >= 0.5f) return {origin_, y > 0 ? u : -u};
                float longitude = (0.5f - x) * glint::kPi, latitude = y * glint::kPi;
                return {origin_,
                        glint::normalize(right_ * std::cos(longitude) + up_ * std::tan(latitude) +
                                         direction_ * std::sin(longitude))};
            }
            case Projection::Cylinder1:
                return {origin_, glint::normalize(r * std::sin(x * angle_) + u * (y * upLength_) +
                                                  d * std::cos(x * angle_))};
            case Projection::Cylinder2:
                return {origin_,
                        glint::normalize(r * (x * rightLength_) + u * std::sin(y * angle_) +
                                         d * std::cos(y * angle_))};
            case Projection::Cylinder3:
                return {origin_ + u * (y * upLength_),
                        glint::normalize(r * std::sin(x * angle_) + d * std::cos(x * angle_))};
            case Projection::Cylinder4:
                return {origin_ + r * (x * rightLength_),
                        glint::normalize(u * std::sin(y * angle_) + d * std::cos(y * angle_))};
            case Projection::Spherical: {
                // POV-Ray turns direction by -latitude about right, then by longitude about up,
                // in its left-handed world; mirrored into Glint's right-handed one, each turn
                // is by the opposite angle.
                Vec3f v = rotated(direction_, r, y * verticalAngle_);
                return {origin_, glint::normalize(rotated(v, u, -x * angle_))};
            }
        }
        return {origin_, d};
    }

    // A pixel at the image centre: |up| / height across at distance |direction| for the planar
    // projections; for the others the angle a pixel turns the ray by, or the width it moves the
    // origin by (a cone of no spread) where the rays are parallel along one axis.
    glint::RayCone pixelCone(int width, int height) const override {
        switch (projection_) {
            case Projection::Perspective:
                return {0, upLength_ / float(height) / glint::length(direction_)};
            case Projection::Orthographic:
                return {upLength_ / float(height), 0};
            case Projection::Fisheye:
                return {0, angle_ * upLength_ / float(height)};
            case Projection::Omnimax:
                return {0, kOmnimaxLens[0] * 2 / float(height)};
            case Projection::UltraWideAngle:
            case Projection::Cylinder1:
            case Projection::Cylinder3:
                return {0, angle_ / float(width)};
            case Projection::Cylinder2:
            case Projection::Cylinder4:
                return {0, angle_ / float(height)};
            case Projection::Panoramic:
                return {0, glint::kPi / float(height)};
            case Projection::Spherical:
                return {0, verticalAngle_ / float(height)};
        }
        return {};
    }

  private:
    // The unit ray `off` radians from the axis, towards (fx, fy) on the image (rad = |(fx, fy)|).
    Vec3f radial(float fx, float fy, float rad, float off) const {
        if (!(rad > 0)) return directionUnit_;
        float s = std::sin(off);
        return glint::normalize(rightUnit_ * (fx / rad * s) + upUnit_ * (fy / rad * s) +
                                directionUnit_ * std::cos(off));
    }

    Vec3f origin_, direction_, right_, up_;
    Vec3f rightUnit_, upUnit_, directionUnit_;
    float rightLength_ = 1, upLength_ = 1;
    Projection projection_ = Projection::Perspective;
    float angle_ = 90 * kDegrees, verticalAngle_ = 45 * kDegrees;
};

constexpr glint::ParamSpec kParams[] = {
    {"position", glint::ParamType::Vec3, "[0, 0, 0]", "eye, or the orthographic image's centre"},
    {"direction", glint::ParamType::Vec3, "[0, 0, -1]", "from the eye to the image centre"},
    {"right", glint::ParamType::Vec3, "[1.333, 0, 0]", "the image's full width"},
    {"up", glint::ParamType::Vec3, "[0, 1, 0]", "the image's full height"},
    {"projection", glint::ParamType::String, "\"perspective\"",
     "perspective, orthographic, fisheye, omnimax, ultra_wide_angle, panoramic, cylinder_1 to "
     "cylinder_4 or spherical"},
    {"angle", glint::ParamType::Float, "90", "degrees: the non-planar projections' angle"},
    {"vertical_angle", glint::ParamType::Float, "0",
     "degrees: the spherical projection's vertical angle (0: half of angle)"},
};

}  // namespace

GLINT_PLUGIN(glint::Kind::Camera, "screen", "camera given by its image plane (POV-Ray's model)",
             kParams, Screen::create)
