// SPDX-License-Identifier: Apache-2.0
// Glint's render of a POV-Ray scene in tests/data/pov against POV-Ray's own render of it
// (tools/pov-reference: POV-Ray 3.7, no antialiasing), as PSNR.
#pragma once

#include "scene/scene.h"
#include "test_support.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace glint::test {

// PSNR over RGB with peak 1, on values clipped to [0, 1] (what a PNG shows).
inline double psnr(const Image& a, const std::vector<float>& ref, int channels) {
    double sum = 0;
    size_t n = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            Colour c = pixel(a, x, y);
            const float* r = &ref[(size_t(y) * size_t(a.width) + size_t(x)) * size_t(channels)];
            const float rgb[3] = {c.r, c.g, c.b};
            for (int k = 0; k < 3; ++k) {
                double d =
                    std::clamp(double(rgb[k]), 0.0, 1.0) - std::clamp(double(r[k]), 0.0, 1.0);
                sum += d * d;
                ++n;
            }
        }
    return 10 * std::log10(1 / std::max(sum / double(n), 1e-30));
}

// Renders tests/data/pov/NAME.pov with Glint at the size of POV-Ray's NAME.exr (in POV-Ray's
// world space, no warnings expected) and returns the PSNR against it; 0 when it cannot.
inline double psnrAgainstPovRay(const std::string& name) {
    const std::string dir = std::string(GLINT_SOURCE_DIR) + "/tests/data/pov/";
    auto in = OIIO::ImageInput::open(dir + name + ".exr");
    EXPECT_TRUE(in);
    if (!in) return 0;
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> ref(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, ref.data()));
    SceneOverrides o;
    o.width = spec.width;
    o.height = spec.height;
    o.renderSpace = RenderSpace::World;
    SceneDescription s = loadScene(dir + name + ".pov", host(), o);
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    RenderResult r = render(s, 1);
    EXPECT_EQ(r.image.width, spec.width);
    if (r.image.width != spec.width) return 0;
    return psnr(r.image, ref, spec.nchannels);
}

}  // namespace glint::test
