// SPDX-License-Identifier: Apache-2.0
// The entry points of glint_imageio.so (imageio_module.cpp), which host/imageio.cpp looks up by
// name: plain C, so that the lookup needs no mangled names.
#pragma once

#include <cstddef>

extern "C" {

/// 1 when OpenImageIO can open the image at `path`; else 0, with its reason in `message`
/// (`size` bytes, NUL-terminated).
__attribute__((visibility("default"))) int glint_imageio_probe(const char* path, char* message,
                                                               size_t size);

/// Encodes `channels` float channels of a width x height image (interleaved, top row first) as
/// a 32-bit float, zip-compressed OpenEXR file in memory, with string attributes keys[i] =
/// values[i]. 1 on success, with the bytes in *bytes (free them with glint_imageio_free); else 0
/// with the reason in `message`.
__attribute__((visibility("default"))) int glint_imageio_encode_exr(
    int width, int height, int channels, const char* const* names, const float* pixels,
    int attributes, const char* const* keys, const char* const* values, unsigned char** bytes,
    size_t* size, char* message, size_t messageSize);
__attribute__((visibility("default"))) void glint_imageio_free(unsigned char* bytes);

/// Bounds the shared ImageCache that every image texture reads through.
__attribute__((visibility("default"))) void glint_imageio_bound_cache(float megabytes);
/// The shared ImageCache's bound, in megabytes.
__attribute__((visibility("default"))) float glint_imageio_cache_bound();
}
