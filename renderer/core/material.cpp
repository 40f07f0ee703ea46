// SPDX-License-Identifier: Apache-2.0
#include <glint/bsdf.h>
#include <glint/material.h>
#include <glint/scene.h>

#include <cmath>

namespace glint {

Colour Material::albedo(const SurfaceHit& hit, const Vec3f& wo) const {
    // A 4 x 4 grid of directions and lobe choices: a fixed pattern, so the guide has no noise.
    constexpr int n = 4;
    Colour sum;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            BsdfSample bs;
            Vec2f u{(float(a) + 0.5f) / n, (float(b) + 0.5f) / n};
            if (sample(hit, wo, (float(a * n + b) + 0.5f) / (n * n), u, &bs) && bs.pdf > 0)
                sum += bs.f * (absCosTheta(bs.wi) / bs.pdf);
        }
    Colour a = sum * (1.f / (n * n));
    return std::isfinite(a.r) && std::isfinite(a.g) && std::isfinite(a.b) ? a : Colour{};
}

}  // namespace glint
