// SPDX-License-Identifier: Apache-2.0
// The oiio output's file encoders, each into memory (the plugin writes the bytes atomically).
// EXR and PNG, the formats renders are written in, go straight to OpenEXR and libpng, the
// libraries OpenImageIO itself writes them with: loading OpenImageIO takes some 0.4 s (Debian's
// build pulls in about 260 libraries, bound at load), OpenEXR and libpng about 1.5 ms together,
// and a render of a small scene is shorter than 0.4 s. JPEG and TIFF go through OpenImageIO,
// which encoder_module.cpp holds in a module of its own, opened on first use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glint::outputs {

/// One metadata attribute; formats that keep only strings take the strings.
struct Attribute {
    enum class Type { String, Int, Float };
    std::string name;
    Type type = Type::String;
    std::string text;
    int integer = 0;
    float real = 0;
};

/// A scene-linear EXR: `names.size()` interleaved float channels; the last `floatChannels` are
/// stored as 32-bit float and the others as half when `half`, all ZIP-compressed (lossless).
/// Throws glint::Error at `path` when OpenEXR fails.
std::vector<unsigned char> encodeExr(int width, int height, const std::vector<std::string>& names,
                                     const std::vector<float>& pixels, bool half, int floatChannels,
                                     const std::vector<Attribute>& attributes,
                                     const std::string& path);

/// An 8-bit RGB or RGBA PNG of display-encoded codes (alpha unassociated); string attributes as
/// tEXt chunks, and the sRGB chunk when `srgb`. Throws glint::Error at `path` when libpng fails.
std::vector<unsigned char> encodePng(int width, int height, int channels,
                                     const std::vector<uint8_t>& codes, bool srgb,
                                     const std::vector<Attribute>& attributes,
                                     const std::string& path);

/// JPEG (8-bit RGB, `quality`) or 16-bit TIFF (RGBA, ZIP) through OpenImageIO, loading it on
/// first use. `codes` are uint8_t for JPEG and uint16_t for TIFF, interleaved.
struct DisplayImage {
    int width = 0, height = 0, channels = 0;
    bool tiff = false;
    int quality = 95;
    const void* codes = nullptr;
    std::string colourSpace;  // written as oiio:ColorSpace (not for TIFF: see encoder_module)
};
std::vector<unsigned char> encodeWithOpenImageIO(const DisplayImage& image,
                                                 const std::vector<Attribute>& attributes,
                                                 const std::string& path);

}  // namespace glint::outputs

/// The entry point of glint_oiio_encoder.so, which encodeWithOpenImageIO opens and calls:
/// false with `error` set when OpenImageIO fails.
extern "C" bool glint_oiio_encode_display(const glint::outputs::DisplayImage* image,
                                          const std::vector<glint::outputs::Attribute>* attributes,
                                          std::vector<unsigned char>* bytes, std::string* error);
