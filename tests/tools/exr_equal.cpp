// SPDX-License-Identifier: Apache-2.0
// exr_equal REFERENCE OTHER: every channel of REFERENCE is in OTHER (by name) with the same bits
// in every pixel. The tool tests compare a distributed render with a single one through it:
// "identical" here means the 32-bit floats, not a difference under a threshold (oiiotool --diff
// would call -0 and +0, or two NaNs, equal).
// Exit status: 0 identical, 1 a pixel or a channel differs, 2 a file cannot be read.
#include <OpenImageIO/imageio.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Exr {
    int width = 0, height = 0;
    std::vector<std::string> channels;
    std::vector<float> pixels;  // interleaved, channels.size() per pixel
};

std::optional<Exr> readExr(const std::string& path) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (!in) {
        std::fprintf(stderr, "exr_equal: cannot read %s: %s\n", path.c_str(),
                     OIIO::geterror().c_str());
        return std::nullopt;
    }
    Exr e;
    e.width = in->spec().width;
    e.height = in->spec().height;
    e.channels = in->spec().channelnames;
    e.pixels.resize(size_t(e.width) * size_t(e.height) * e.channels.size());
    if (!in->read_image(0, 0, 0, -1, OIIO::TypeFloat, e.pixels.data())) {
        std::fprintf(stderr, "exr_equal: cannot read the pixels of %s: %s\n", path.c_str(),
                     in->geterror().c_str());
        return std::nullopt;
    }
    return e;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: exr_equal REFERENCE.exr OTHER.exr\n");
        return 2;
    }
    const std::optional<Exr> a = readExr(argv[1]), b = readExr(argv[2]);
    if (!a || !b) return 2;
    if (a->width != b->width || a->height != b->height) {
        std::printf("size differs: %dx%d against %dx%d\n", a->width, a->height, b->width,
                    b->height);
        return 1;
    }
    const size_t pixels = size_t(a->width) * size_t(a->height);
    int status = 0;
    for (size_t c = 0; c < a->channels.size(); ++c) {
        size_t d = 0;
        while (d < b->channels.size() && b->channels[d] != a->channels[c]) ++d;
        if (d == b->channels.size()) {
            std::printf("%s: missing from %s\n", a->channels[c].c_str(), argv[2]);
            status = 1;
            continue;
        }
        size_t differing = 0;
        for (size_t p = 0; p < pixels; ++p)
            differing += std::bit_cast<uint32_t>(a->pixels[p * a->channels.size() + c]) !=
                         std::bit_cast<uint32_t>(b->pixels[p * b->channels.size() + d]);
        std::printf("%s: %zu of %zu pixels differ\n", a->channels[c].c_str(), differing, pixels);
        if (differing) status = 1;
    }
    if (status == 0)
        std::printf("identical: %zu channels of %zu pixels\n", a->channels.size(), pixels);
    return status;
}
