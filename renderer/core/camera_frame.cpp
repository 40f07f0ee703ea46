// SPDX-License-Identifier: Apache-2.0
#include <glint/camera.h>

namespace glint {

CameraFrame lookAtFrame(const ParamDict& params) {
    Vec3f position = params.getRenderPoint("position"), lookAt = params.getRenderPoint("look_at");
    Vec3f up = params.getRenderVector("up");
    Vec3f forward = lookAt - position;
    if (!(length(forward) > 0)) params.error("look_at", "must differ from position");
    forward = normalize(forward);
    if (!(length(up) > 0)) params.error("up", "must not be zero");
    Vec3f right = cross(forward, normalize(up));
    // sin of the angle between up and the view: below float resolution the frame is undefined.
    if (!(length(right) > std::numeric_limits<float>::epsilon()))
        params.error("up", "must not be parallel to the viewing direction");
    right = normalize(right);
    return {position, forward, right, cross(right, forward)};
}

}  // namespace glint
