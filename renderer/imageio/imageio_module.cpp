// SPDX-License-Identifier: Apache-2.0
// The engine's only OpenImageIO calls, in a module of their own (glint_imageio.so) that
// host/imageio.cpp opens on first use: OpenImageIO brings some 260 shared libraries whose loading
// and symbol binding cost about 0.3 s, which a process that reads no image (glint plugins, a
// render of analytic shapes to EXR without image textures) should not pay. Plain C entry points,
// looked up by name; the module is built with the program and never versioned apart from it.
#include "imageio/imageio_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

void copyMessage(const std::string& text, char* out, size_t size) {
    if (size == 0) return;
    size_t n = std::min(text.size(), size - 1);
    std::memcpy(out, text.data(), n);
    out[n] = '\0';
}

}  // namespace

int glint_imageio_probe(const char* path, char* message, size_t size) {
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
    if (in) return 1;
    copyMessage(OIIO::geterror(), message, size);
    return 0;
}

void glint_imageio_bound_cache(float megabytes) {
    OIIO::ImageCache::create(/*shared=*/true)->attribute("max_memory_MB", megabytes);
}

float glint_imageio_cache_bound() {
    float megabytes = 0;
    OIIO::ImageCache::create(/*shared=*/true)->getattribute("max_memory_MB", megabytes);
    return megabytes;
}

int glint_imageio_encode_exr(int width, int height, int channels, const char* const* names,
                             const float* pixels, int attributes, const char* const* keys,
                             const char* const* values, unsigned char** bytes, size_t* size,
                             char* message, size_t messageSize) {
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeFloat);
    spec.channelnames.assign(names, names + channels);
    spec.alpha_channel = channels >= 4 ? 3 : -1;
    spec.attribute("compression", "zip");
    for (int i = 0; i < attributes; ++i) spec.attribute(keys[i], values[i]);
    // In memory, so that the caller writes the bytes all or nothing (glint::AtomicFile).
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("exr");
    if (!out) {
        copyMessage(OIIO::geterror(), message, messageSize);
        return 0;
    }
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput memory(encoded);
    if (!out->set_ioproxy(&memory) || !out->open("memory.exr", spec) ||
        !out->write_image(OIIO::TypeFloat, pixels) || !out->close()) {
        copyMessage(out->geterror(), message, messageSize);
        return 0;
    }
    *bytes = static_cast<unsigned char*>(std::malloc(encoded.size()));
    if (!*bytes) {
        copyMessage("out of memory", message, messageSize);
        return 0;
    }
    std::memcpy(*bytes, encoded.data(), encoded.size());
    *size = encoded.size();
    return 1;
}

void glint_imageio_free(unsigned char* bytes) {
    std::free(bytes);
}
