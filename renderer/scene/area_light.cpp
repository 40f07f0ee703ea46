// SPDX-License-Identifier: Apache-2.0
#include "scene/area_light.h"

#include <algorithm>
#include <cmath>

namespace glint {

MeshAreaLight::MeshAreaLight(const TriangleMesh& mesh, const Transform& renderFromObject,
                             const Material& material)
    : material_(material) {
    double total = 0;
    std::vector<double> areas;
    partOfTriangle_.assign(mesh.triangleCount(), kNoPart);
    for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        Triangle tri;
        tri.p0 = renderFromObject.point(mesh.positions[mesh.indices[3 * t]]);
        tri.p1 = renderFromObject.point(mesh.positions[mesh.indices[3 * t + 1]]);
        tri.p2 = renderFromObject.point(mesh.positions[mesh.indices[3 * t + 2]]);
        Vec3f c = cross(tri.p1 - tri.p0, tri.p2 - tri.p0);
        float twiceArea = length(c);
        if (!(twiceArea > 0) || !std::isfinite(twiceArea)) continue;  // degenerate: emits nothing
        tri.n = c / twiceArea;
        tri.index = t;
        tri.area = 0.5f * twiceArea;
        partOfTriangle_[t] = uint32_t(triangles_.size());
        triangles_.push_back(tri);
        areas.push_back(0.5 * double(twiceArea));
        total += areas.back();
    }
    totalArea_ = float(total);
    double acc = 0;
    for (double a : areas) {
        acc += a;
        cdf_.push_back(float(acc / total));
    }
    if (!cdf_.empty()) cdf_.back() = 1;
    // For light selection: the emission straight out of the first triangle's centre.
    if (!triangles_.empty()) {
        const Triangle& t = triangles_.front();
        SurfaceHit h;
        h.p = (t.p0 + t.p1 + t.p2) * (1.f / 3);
        h.ng = h.ns = t.n;
        h.material = &material_;
        meanRadiance_ = material_.emitted(h, {0, 0, 1});
        twoSided_ = !material_.emitted(h, {0, 0, -1}).isBlack();
    }
}

bool MeshAreaLight::sample(const Vec3f& p, Vec2f u, LightSample* s) const {
    if (triangles_.empty()) return false;
    // u.x picks the triangle and, rescaled within its step of the CDF, stays uniform for the
    // point on it.
    size_t i = size_t(std::upper_bound(cdf_.begin(), cdf_.end(), u.x) - cdf_.begin());
    i = std::min(i, triangles_.size() - 1);
    float lo = i > 0 ? cdf_[i - 1] : 0.f, width = cdf_[i] - lo;
    float ux = width > 0 ? std::clamp((u.x - lo) / width, 0.f, 1.f) : 0.5f;
    return sampleTriangle(triangles_[i], totalArea_, p, {ux, u.y}, s);
}

bool MeshAreaLight::sampleTriangle(const Triangle& t, float area, const Vec3f& p, Vec2f u,
                                   LightSample* s) const {
    float ux = u.x;
    // Uniform on the triangle (pbrt-v4's SampleUniformTriangle in its square-root form).
    float su = std::sqrt(ux);
    float b0 = 1 - su, b1 = u.y * su, b2 = 1 - b0 - b1;
    Vec3f q = t.p0 * b0 + t.p1 * b1 + t.p2 * b2;
    // The point's rounding: the barycentric sum is within gamma(6) of its terms' magnitudes.
    Vec3f qError = (abs(t.p0 * b0) + abs(t.p1 * b1) + abs(t.p2 * b2)) * gamma(6);
    Vec3f d = q - p;
    float dist2 = dot(d, d);
    if (!(dist2 > 0)) return false;
    float dist = std::sqrt(dist2);
    Vec3f wi = d / dist;
    float cosLight = std::abs(dot(t.n, wi));
    if (!(cosLight > 0)) return false;
    SurfaceHit h;
    h.p = q;
    h.pError = qError;
    h.ng = h.ns = t.n;
    h.material = &material_;
    h.light = this;
    Frame frame = Frame::fromNormal(t.n);
    Colour L = material_.emitted(h, frame.toLocal(-wi));
    if (L.isBlack()) return false;
    // The shadow ray stops short of the light's own surface: its end is moved off the surface by
    // the point's error bound, towards p, so that the light cannot occlude itself.
    Vec3f end = offsetRayOrigin(q, qError, t.n, -wi);
    s->wi = wi;
    s->distance = length(end - p);
    s->radiance = L;
    s->pdf = dist2 / (cosLight * area);
    s->delta = false;
    s->primitive = t.index;
    return std::isfinite(s->pdf);
}

float MeshAreaLight::pdfOfHit(const Vec3f& p, const SurfaceHit& onLight) const {
    Vec3f d = onLight.p - p;
    float dist2 = dot(d, d);
    float cosLight = std::abs(dot(onLight.ng, d)) / std::sqrt(dist2);
    if (!(cosLight > 0) || !(totalArea_ > 0)) return 0;
    float pdf = dist2 / (cosLight * totalArea_);
    return std::isfinite(pdf) ? pdf : 0;
}

LightBounds MeshAreaLight::partBounds(uint32_t part) const {
    const Triangle& t = triangles_[part];
    LightBounds b;
    b.bounds.extend(t.p0);
    b.bounds.extend(t.p1);
    b.bounds.extend(t.p2);
    b.phi = kPi * t.area * luminance(meanRadiance_);
    b.w = t.n;
    b.cosThetaO = 1;
    b.cosThetaE = 0;
    b.twoSided = twoSided_;
    return b;
}

bool MeshAreaLight::samplePart(uint32_t part, const Vec3f& p, Vec2f u, LightSample* s) const {
    return part < triangles_.size() &&
           sampleTriangle(triangles_[part], triangles_[part].area, p, u, s);
}

uint32_t MeshAreaLight::partOf(const SurfaceHit& onLight) const {
    return onLight.primitiveId < partOfTriangle_.size() ? partOfTriangle_[onLight.primitiveId]
                                                        : kNoPart;
}

float MeshAreaLight::pdfOfHitInPart(const Vec3f& p, const SurfaceHit& onLight) const {
    uint32_t part = partOf(onLight);
    if (part == kNoPart) return 0;
    Vec3f d = onLight.p - p;
    float dist2 = dot(d, d);
    float cosLight = std::abs(dot(onLight.ng, d)) / std::sqrt(dist2);
    if (!(cosLight > 0)) return 0;
    float pdf = dist2 / (cosLight * triangles_[part].area);
    return std::isfinite(pdf) ? pdf : 0;
}

float MeshAreaLight::power(const Bounds3f&) const {
    // A Lambertian emitter radiates pi * L per unit area on its emitting side.
    return kPi * totalArea_ * luminance(meanRadiance_);
}

}  // namespace glint
