// SPDX-License-Identifier: Apache-2.0
// glint_oiio_encoder.so: the oiio output's JPEG and TIFF encoding through OpenImageIO, in a
// module of its own beside the plugin (plugins/oiio/), so that loading OpenImageIO's libraries
// is paid only by a render that writes one of those formats (see image_files.h).
#include "image_files.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using glint::outputs::Attribute;
using glint::outputs::DisplayImage;

// Encodes into memory: writing the bytes ourselves (the plugin, atomically) is what makes I/O
// errors visible, since libjpeg calls exit() on a failed write.
bool encode(const DisplayImage& image, const std::vector<Attribute>& attributes,
            std::vector<unsigned char>& bytes, std::string& error) {
    const OIIO::TypeDesc type = image.tiff ? OIIO::TypeUInt16 : OIIO::TypeUInt8;
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    if (image.channels == 4) {
        spec.alpha_channel = 3;
        // The colour is display-encoded, so alpha must not be divided out again by the writer.
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    if (image.tiff)
        spec.attribute("compression", "zip");
    else
        spec.attribute("Compression", "jpeg:" + std::to_string(image.quality));
    // Not for TIFF: OpenImageIO 2.4 turns it into an EXIF directory, and EXIF written through an
    // I/O proxy yields a TIFF without its ImageLength tag (fixed in OpenImageIO PR #4300).
    if (!image.tiff) spec.attribute("oiio:ColorSpace", image.colourSpace);
    // JPEG and TIFF keep only the standard tags of these.
    for (const Attribute& a : attributes)
        if (a.name == "Software" || a.name == "ImageDescription") spec.attribute(a.name, a.text);

    const char* name = image.tiff ? "out.tif" : "out.jpg";  // picks the writer, nothing more
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(name);
    if (!out) {
        error = OIIO::geterror();
        return false;
    }
    if (!out->supports("ioproxy")) {
        error = "the " + std::string(out->format_name()) + " writer cannot write to memory";
        return false;
    }
    OIIO::Filesystem::IOVecOutput memory(bytes);
    if (!out->set_ioproxy(&memory)) {
        error = out->geterror();
        return false;
    }
    if (!out->open(name, spec) || !out->write_image(type, image.codes) || !out->close()) {
        error = out->geterror();
        return false;
    }
    return true;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool glint_oiio_encode_display(
    const DisplayImage* image, const std::vector<Attribute>* attributes,
    std::vector<unsigned char>* bytes, std::string* error) {
    try {
        return encode(*image, *attributes, *bytes, *error);
    } catch (const std::exception& e) {
        *error = e.what();
        return false;
    }
}
