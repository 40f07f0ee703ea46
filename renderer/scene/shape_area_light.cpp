// SPDX-License-Identifier: Apache-2.0
#include "scene/shape_area_light.h"

#include <cmath>

namespace glint {

namespace {

// The uniform scale of a transform whose linear part is a rotation times it, or nothing. Its
// columns must be orthogonal and of one length to within the rounding of the double products
// that composed it (gammaD(16) of the squared scale covers a long chain of rotations).
std::optional<double> uniformScale(const Transform& t) {
    const Matrix4& m = t.matrix();
    Vec3d c[3];
    for (int j = 0; j < 3; ++j) c[j] = {m.m[0][j], m.m[1][j], m.m[2][j]};
    double s2 = dot(c[0], c[0]);
    if (!(s2 > 0) || !std::isfinite(s2)) return std::nullopt;
    const double tolerance = gammaD(16) * s2;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(dot(c[i], c[i]) - s2) > tolerance) return std::nullopt;
        for (int j = i + 1; j < 3; ++j)
            if (std::abs(dot(c[i], c[j])) > tolerance) return std::nullopt;
    }
    return std::sqrt(s2);
}

}  // namespace

std::optional<ShapeAreaLight> ShapeAreaLight::make(const Shape& shape,
                                                   const Transform& renderFromObject,
                                                   const Material& material) {
    if (shape.primitiveCount() != 1 || !(shape.area() > 0)) return std::nullopt;
    std::optional<double> scale = uniformScale(renderFromObject);
    if (!scale) return std::nullopt;
    return ShapeAreaLight(shape, renderFromObject, *scale, material);
}

ShapeAreaLight::ShapeAreaLight(const Shape& shape, const Transform& renderFromObject, double scale,
                               const Material& material)
    : shape_(shape),
      renderFromObject_(renderFromObject),
      objectFromRender_(renderFromObject.inverse()),
      area_(float(double(shape.area()) * scale * scale)),
      material_(material) {
    // For light selection: the emission straight out of a point of the surface, sampled from the
    // origin or, where that sees nothing of it (a flat shape whose plane holds the origin), from
    // one of six points a diagonal of its box away from the box's centre along the axes: a plane
    // holds at most four of them (both of an axis's pair only if it holds the centre and that
    // axis, which not all three can be).
    ShapeSample s;
    Bounds3f box = shape.bounds(0);
    for (int corner = 0; corner < 8; ++corner)
        bounds_.extend(renderFromObject.point(Vec3f{corner & 1 ? box.upper.x : box.lower.x,
                                                    corner & 2 ? box.upper.y : box.lower.y,
                                                    corner & 4 ? box.upper.z : box.lower.z}));
    Vec3f centre = (box.lower + box.upper) * 0.5f;
    float reach = length(box.upper - box.lower);
    bool found = shape.sampleFrom({0, 0, 0}, {0.5f, 0.5f}, &s);
    for (int k = 0; k < 6 && !found; ++k) {
        Vec3f ref = centre;
        ref[k % 3] += k < 3 ? reach : -reach;
        found = shape.sampleFrom(ref, {0.5f, 0.5f}, &s);
    }
    if (found) {
        SurfaceHit h;
        h.p = renderFromObject.point(s.p);
        h.ng = h.ns = normalize(renderFromObject.normal(s.n));
        h.material = &material;
        meanRadiance_ = material.emitted(h, {0, 0, 1});
    }
}

bool ShapeAreaLight::sample(const Vec3f& p, Vec2f u, LightSample* s) const {
    ShapeSample ss;
    if (!shape_.sampleFrom(objectFromRender_.point(p), u, &ss)) return false;
    Vec3f qError;
    Vec3f q = renderFromObject_.point(ss.p, ss.pError, &qError);
    Vec3f n = normalize(renderFromObject_.normal(ss.n));
    Vec3f d = q - p;
    float dist2 = dot(d, d);
    if (!(dist2 > 0)) return false;
    Vec3f wi = d / std::sqrt(dist2);
    SurfaceHit h;
    h.p = q;
    h.pError = qError;
    h.ng = h.ns = n;
    h.material = &material_;
    h.light = this;
    Colour L = material_.emitted(h, Frame::fromNormal(n).toLocal(-wi));
    if (L.isBlack()) return false;
    // As for mesh lights: the shadow ray ends off the surface by the point's error bound, and
    // ignores the shape itself, which (convex or flat) cannot hide its own point from p.
    Vec3f end = offsetRayOrigin(q, qError, n, -wi);
    s->wi = wi;
    s->distance = length(end - p);
    s->radiance = L;
    s->pdf = ss.pdf;  // per unit solid angle: a similarity keeps solid angles
    s->delta = false;
    s->primitive = 0;
    return std::isfinite(s->pdf) && s->pdf > 0;
}

float ShapeAreaLight::pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const {
    Vec3f n = normalize(objectFromRender_.normal(onLight.ng));
    float pdf = shape_.pdfFrom(objectFromRender_.point(p), objectFromRender_.point(onLight.p), n);
    return std::isfinite(pdf) && pdf > 0 ? pdf : 0;
}

LightBounds ShapeAreaLight::partBounds(uint32_t) const {
    LightBounds b;
    b.bounds = bounds_;
    b.phi = power({});
    return b;
}

float ShapeAreaLight::power(const Bounds3f&) const {
    // A Lambertian emitter radiates pi * L per unit area on its emitting side.
    return kPi * area_ * luminance(meanRadiance_);
}

}  // namespace glint
