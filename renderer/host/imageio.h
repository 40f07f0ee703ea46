// SPDX-License-Identifier: Apache-2.0
// The engine's use of OpenImageIO, through glint_imageio.so (imageio/imageio_module.cpp), which
// is opened only when an image must be read: so that a process that reads none never loads
// OpenImageIO's libraries.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace glint::imageio {

/// Empty when OpenImageIO can open the image at `path`, else its reason. Loads OpenImageIO.
/// Throws glint::Error when glint_imageio.so cannot be loaded.
std::string probe(const std::string& path);

/// Bounds OpenImageIO's shared image cache, which the image texture and environment plugins read
/// through, to `megabytes`, when this process has loaded OpenImageIO (through a plugin or
/// probe()); without it nothing reads through that cache and there is nothing to bound.
void boundTextureCache(int megabytes);
/// The shared image cache's bound in megabytes, as OpenImageIO reports it. Loads OpenImageIO.
float textureCacheBound();

/// `channels.size()` float channels of a width x height image, interleaved, as a 32-bit float
/// OpenEXR file in memory with the string attributes given. Throws glint::Error at `path` (the
/// file it is for, for messages) when OpenImageIO fails.
std::vector<unsigned char> encodeExr(
    int width, int height, const std::vector<std::string>& channels,
    const std::vector<float>& pixels,
    const std::vector<std::pair<std::string, std::string>>& attributes, const std::string& path);

}  // namespace glint::imageio
