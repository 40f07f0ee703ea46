// SPDX-License-Identifier: Apache-2.0
#include "image_files.h"

#include <glint/error.h>

#include <png.h>

#include <csetjmp>
#include <memory>

namespace glint::outputs {

namespace {

// libpng reports errors by longjmp to the setjmp in encodePng; its message is kept here first.
struct PngState {
    std::vector<unsigned char>* bytes = nullptr;
    std::string error;
};

void onError(png_structp png, png_const_charp message) {
    static_cast<PngState*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void onWarning(png_structp /*png*/, png_const_charp /*message*/) {}

void onWrite(png_structp png, png_bytep data, png_size_t length) {
    auto* state = static_cast<PngState*>(png_get_io_ptr(png));
    state->bytes->insert(state->bytes->end(), data, data + length);
}

void onFlush(png_structp /*png*/) {}

}  // namespace

std::vector<unsigned char> encodePng(int width, int height, int channels,
                                     const std::vector<uint8_t>& codes, bool srgb,
                                     const std::vector<Attribute>& attributes,
                                     const std::string& path) {
    std::vector<unsigned char> bytes;
    PngState state{&bytes, {}};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
    if (!png) throw Error(FileLoc{path}, "libpng: cannot create a writer");
    png_infop info = png_create_info_struct(png);
    // Everything libpng's longjmp may skip is created before setjmp, and freed after it.
    std::vector<png_text> texts;
    std::vector<png_bytep> rows(static_cast<size_t>(height));
    for (int y = 0; y < height; ++y)
        rows[y] =
            const_cast<png_bytep>(codes.data() + size_t(y) * size_t(width) * size_t(channels));
    for (const Attribute& a : attributes) {
        if (a.type != Attribute::Type::String) continue;
        png_text t{};
        t.compression = PNG_TEXT_COMPRESSION_NONE;
        t.key = const_cast<png_charp>(a.name.c_str());
        t.text = const_cast<png_charp>(a.text.c_str());
        t.text_length = a.text.size();
        texts.push_back(t);
    }
    // NOLINTNEXTLINE(cert-err52-cpp): libpng's error protocol is setjmp/longjmp
    if (info && setjmp(png_jmpbuf(png)) == 0) {
        png_set_write_fn(png, &state, onWrite, onFlush);
        png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), 8,
                     channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
        if (!texts.empty()) png_set_text(png, info, texts.data(), int(texts.size()));
        png_set_rows(png, info, rows.data());
        png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    } else if (state.error.empty()) {
        state.error = "out of memory";
    }
    png_destroy_write_struct(&png, &info);
    if (!state.error.empty()) throw Error(FileLoc{path}, "libpng: " + state.error);
    return bytes;
}

}  // namespace glint::outputs
