// SPDX-License-Identifier: Apache-2.0
// A pigment's image_map, as POV-Ray 3.7's Parse_Image and Parse_Image_Map read it: the `image`
// texture with one of POV-Ray's projections, the file found as #include finds one, decoded by
// the gammas POV-Ray would decode it by.
#include "scene/pov/parser.h"

#include <cmath>
#include <filesystem>
#include <set>

namespace glint::pov {

namespace {

// POV-Ray's file type keywords; the file itself is read by whatever OpenImageIO makes of it.
const std::set<std::string> kImageTypes = {"gif",  "tga",  "iff", "ppm", "pgm", "png",
                                           "jpeg", "tiff", "bmp", "exr", "hdr", "sys"};

}  // namespace

ObjectDesc Parser::parseImageMap(const Token& keyword) {
    Nest nest(*this);
    ObjectDesc image;
    image.type = "image";
    image.loc = image.typeLoc = keyword.loc;
    auto add = [&](const char* name, const FileLoc& loc, ParamValue v) {
        image.params.add(name, loc, std::move(v));
    };
    expect("{");
    if (peek().kind == Token::Kind::Identifier && kImageTypes.count(peek().text)) next();
    FileLoc fileLoc = peek().loc;
    std::string name = parseString();
    // Absolute: the image texture would take a relative name as relative to this file's folder,
    // and it was found relative to the working directory.
    std::string found =
        std::filesystem::absolute(findFile(name, fileLoc, "image file")).lexically_normal();
    add("file", fileLoc, ParamValue::ofString(found, fileLoc));

    // The values POV-Ray lights with are the file's, decoded by the file's gamma and encoded by
    // the working gamma (assumed_gamma). Scenes before 3.7 take the file's values as they are
    // (their working gamma decodes and encodes), unless `gamma` says how the file is encoded.
    bool mode37 = version_ >= 3.7 - 1e-9;
    double working = mode37 || assumedGammaGiven_ ? assumedGamma_ : 1;
    std::string space = mode37 ? "file" : "linear";
    double exponent = mode37 ? 1 / working : 1;
    if (accept("gamma")) {
        if (accept("srgb")) {
            space = "sRGB";
            exponent = 1 / working;
        } else {
            FileLoc gl = peek().loc;
            double g = parseFloat();
            if (!(g > 0) || !std::isfinite(g)) fail(gl, "gamma value must be positive");
            space = "linear";
            exponent = g / working;
        }
    }
    add("colour_space", fileLoc, ParamValue::ofString(space, fileLoc));
    if (exponent != 1) add("exponent", fileLoc, ParamValue::ofNumber(exponent, fileLoc));
    // POV-Ray's alpha is transmit: 1 - alpha lets light through untinted.
    add("alpha", fileLoc, ParamValue::ofString("transmit", fileLoc));

    std::string projection = "planar", filter = "closest";
    FileLoc projectionLoc = keyword.loc, filterLoc = keyword.loc;
    for (;;) {
        const Token& k = peek();
        if (k.is("}")) break;
        if (k.kind == Token::Kind::End) expected("'}'");
        Token w = next();
        if (w.is("once")) {
            add("once", w.loc, ParamValue::ofBool(true, w.loc));
        } else if (w.is("map_type")) {
            projectionLoc = peek().loc;
            double type = parseFloat();
            // POV-Ray's map types: 0 planar, 1 spherical, 2 cylindrical, 5 torus; 3 and 4
            // (parabolic, hyperbolic) it refuses.
            if (type == 0)
                projection = "planar";
            else if (type == 1)
                projection = "spherical";
            else if (type == 2)
                projection = "cylindrical";
            else if (type == 5)
                projection = "torus";
            else
                fail(projectionLoc,
                     "invalid map_type value (0 planar, 1 spherical, 2 "
                     "cylindrical or 5 torus)");
        } else if (w.is("interpolate")) {
            filterLoc = peek().loc;
            double type = parseFloat();
            if (type == 2)
                filter = "bilinear";
            else if (type == 3)
                filter = "catmull_rom";
            else if (type == 4)
                filter = "normalized_distance";
            else
                fail(filterLoc,
                     "invalid interpolate value (2 bilinear, 3 bicubic or 4 "
                     "normalized distance, as POV-Ray 3.7 takes)");
        } else if (w.is("filter") || w.is("transmit")) {
            if (accept("all")) {
                FileLoc l = peek().loc;
                double v = parseFloat();
                const char* key = w.is("filter") ? "filter_all" : "transmit_all";
                if (image.params.find(key)) fail(w.loc, "'" + w.text + " all' given twice");
                add(key, l, ParamValue::ofNumber(v, l));
            } else {
                // A palette entry's filter or transmit: OpenImageIO gives palette images as
                // their colours, without the index.
                parseFloat();
                accept(",");
                parseFloat();
                unsupported(w.loc, "'" + w.text + "' of one palette index in an image_map");
            }
        } else if (w.is("use_color") || w.is("use_colour") || w.is("use_index")) {
            // The colours are used either way: an index is not kept (see above).
            if (w.is("use_index")) unsupported(w.loc, "'use_index' in an image_map");
        } else if (w.is("premultiplied")) {
            parseFloat();
            unsupported(w.loc, "'premultiplied' in an image_map");
        } else if (w.is("repeat") || w.is("offset")) {
            parseVectorN(2);
            unsupported(w.loc, "'" + w.text + "' in an image_map");
        } else {
            fail(w.loc,
                 "expected an image_map item (map_type, once, interpolate, filter, "
                 "transmit, ...) or '}', found " +
                     describe(w));
        }
    }
    expect("}");
    add("projection", projectionLoc, ParamValue::ofString(projection, projectionLoc));
    add("filter", filterLoc, ParamValue::ofString(filter, filterLoc));
    return image;
}

}  // namespace glint::pov
