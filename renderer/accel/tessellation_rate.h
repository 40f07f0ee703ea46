// SPDX-License-Identifier: Apache-2.0
// Tessellation rates that follow an edge's size on screen, for Embree's subdivision geometry:
// pure functions of render-space points and the camera's pixel cone, so that tests can check
// them without building a scene.
#pragma once

#include <glint/camera.h>
#include <glint/math.h>
#include <glint/texture.h>

namespace glint::accel {

/// How wide one pixel of the image is at a render-space point: the camera's pixel cone
/// (Camera::pixelCone), widening from its eye.
struct PixelFootprint {
    Vec3f eye;
    RayCone cone;
    /// False for cameras that report no cone: they give no screen size to follow.
    bool known() const { return cone.width > 0 || cone.spread > 0; }
};

PixelFootprint pixelFootprint(const Camera& camera, int width, int height);

/// Segments along the edge from `a` to `b` (render space) so that each spans at most
/// `pixelsPerSegment` pixels where the edge comes nearest the eye: rounded up, and clamped to
/// Embree's 1 to 4096. Symmetric in a and b, so that both faces of an edge dice it alike.
float edgeSegments(const Vec3f& a, const Vec3f& b, const PixelFootprint& footprint,
                   float pixelsPerSegment);

/// Segments along the edge from `a` to `b` (render space) so that a dicing of cells that size
/// keeps within `maxPixelError` pixels of a surface of largest principal curvature `curvature`
/// (render space) where the edge comes nearest the eye: a cell of side s lies within k s^2 / 4
/// of the surface (the sagitta of its diagonal, sqrt(2) s), so s = sqrt(4 e w / k) at pixel
/// width w. Rounded up, clamped to 1 to 4096, symmetric in a and b.
float autoEdgeSegments(const Vec3f& a, const Vec3f& b, float curvature,
                       const PixelFootprint& footprint, float maxPixelError);

}  // namespace glint::accel
