// SPDX-License-Identifier: Apache-2.0
#include "image_files.h"

#include <glint/error.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <Imath/half.h>

#include <exception>

namespace glint::outputs {

std::vector<unsigned char> encodeExr(int width, int height, const std::vector<std::string>& names,
                                     const std::vector<float>& pixels, bool half, int floatChannels,
                                     const std::vector<Attribute>& attributes,
                                     const std::string& path) {
    const int channels = int(names.size());
    try {
        Imf::Header header(width, height);
        header.compression() = Imf::ZIP_COMPRESSION;  // lossless; the EXR default, stated
        for (int c = 0; c < channels; ++c) {
            const bool asHalf = half && c < channels - floatChannels;
            header.channels().insert(names[c], Imf::Channel(asHalf ? Imf::HALF : Imf::FLOAT));
        }
        for (const Attribute& a : attributes) {
            if (a.type == Attribute::Type::Int)
                header.insert(a.name, Imf::IntAttribute(a.integer));
            else if (a.type == Attribute::Type::Float)
                header.insert(a.name, Imf::FloatAttribute(a.real));
            else
                header.insert(a.name, Imf::StringAttribute(a.text));
        }

        // OpenEXR writes a channel only from a slice of its own type, so half channels get
        // planes of half, rounded to nearest as OpenImageIO did (Imath's conversion); the
        // caller has clamped the values to the type's range. Float channels are read in place.
        Imf::FrameBuffer frame;
        const size_t pixelCount = size_t(width) * size_t(height);
        std::vector<std::vector<Imath::half>> planes;
        planes.reserve(size_t(channels));
        for (int c = 0; c < channels; ++c) {
            const bool asHalf = half && c < channels - floatChannels;
            if (asHalf) {
                std::vector<Imath::half>& plane = planes.emplace_back(pixelCount);
                for (size_t p = 0; p < pixelCount; ++p)
                    plane[p] = Imath::half(pixels[p * size_t(channels) + size_t(c)]);
                frame.insert(names[c],
                             Imf::Slice(Imf::HALF, reinterpret_cast<char*>(plane.data()),
                                        sizeof(Imath::half), sizeof(Imath::half) * size_t(width)));
            } else {
                const size_t xStride = sizeof(float) * size_t(channels);
                frame.insert(
                    names[c],
                    Imf::Slice(Imf::FLOAT,
                               reinterpret_cast<char*>(const_cast<float*>(pixels.data() + c)),
                               xStride, xStride * size_t(width)));
            }
        }
        Imf::StdOSStream stream;
        {
            Imf::OutputFile file(stream, header);
            file.setFrameBuffer(frame);
            file.writePixels(height);
        }  // the file is complete (its offset table written) once OutputFile is gone
        const std::string data = stream.str();
        return {data.begin(), data.end()};
    } catch (const std::exception& e) {
        throw Error(FileLoc{path}, std::string("OpenEXR: ") + e.what());
    }
}

}  // namespace glint::outputs
