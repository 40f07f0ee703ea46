// SPDX-License-Identifier: Apache-2.0
#include "accel/tessellation_rate.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace glint::accel {

namespace {

// Embree clamps edge levels to this.
constexpr double kMaxSegments = 4096;

bool lexicographicallyLess(const Vec3f& a, const Vec3f& b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// The edge's length and the width of a pixel where it comes nearest the eye.
std::pair<double, double> edgeOnScreen(const Vec3f& a, const Vec3f& b,
                                       const PixelFootprint& footprint) {
    // One order of the endpoints whichever face asks, so that the rate is the same bit for bit.
    Vec3d p(a), q(b);
    if (lexicographicallyLess(b, a)) std::swap(p, q);
    Vec3d e(footprint.eye), pq = q - p;
    double len2 = dot(pq, pq);
    double t = len2 > 0 ? std::clamp(dot(e - p, pq) / len2, 0.0, 1.0) : 0.0;
    double distance = length(p + pq * t - e);
    return {std::sqrt(len2),
            double(footprint.cone.width) + double(footprint.cone.spread) * distance};
}

float clampSegments(double segments) {
    // Also where the pixel is zero wide (the eye on the edge of a pinhole camera): as fine as
    // Embree goes. NaN cannot reach here from finite, checked positions.
    if (!(segments < kMaxSegments)) return float(kMaxSegments);
    return float(std::max(segments, 1.0));
}

}  // namespace

PixelFootprint pixelFootprint(const Camera& camera, int width, int height) {
    Ray centre = camera.generateRay({0.5f * float(width), 0.5f * float(height)}, width, height);
    return {centre.o, camera.pixelCone(width, height)};
}

float edgeSegments(const Vec3f& a, const Vec3f& b, const PixelFootprint& footprint,
                   float pixelsPerSegment) {
    auto [len, pixel] = edgeOnScreen(a, b, footprint);
    return clampSegments(std::ceil(len / pixel / double(pixelsPerSegment)));
}

float autoEdgeSegments(const Vec3f& a, const Vec3f& b, float curvature,
                       const PixelFootprint& footprint, float maxPixelError) {
    if (!(curvature > 0)) return 1;
    auto [len, pixel] = edgeOnScreen(a, b, footprint);
    const double side = std::sqrt(4 * double(maxPixelError) * pixel / double(curvature));
    return clampSegments(std::ceil(len / side));
}

}  // namespace glint::accel
