// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/math.h>
#include <glint/object.h>
#include <glint/params.h>
#include <glint/texture.h>

namespace glint {

/// An orthonormal camera frame: `forward` along the view, `right` and `up` spanning the image.
struct CameraFrame {
    Vec3f origin, forward, right, up;
};

/// Builds the frame from the parameters "position", "look_at" and "up" (all vec3), reporting a
/// degenerate combination at the parameter responsible.
GLINT_API CameraFrame lookAtFrame(const ParamDict& params);

class GLINT_API Camera : public Object {
  public:
    /// The ray through the continuous raster position `pRaster` (x right, y down, pixel (i, j)
    /// covers [i, i+1) x [j, j+1)) of an image `width` x `height` pixels. Directions are unit,
    /// or zero where the camera sees nothing (POV-Ray's fisheye outside its circle): that
    /// sample is black and transparent, and no ray is traced.
    virtual Ray generateRay(Vec2f pRaster, int width, int height) const = 0;
    /// The cone one pixel's rays stand for near the image centre, in an image `width` x
    /// `height`: textures are filtered over its footprint. No cone (the default) means point
    /// lookups.
    virtual RayCone pixelCone(int /*width*/, int /*height*/) const { return {}; }
};

}  // namespace glint
