// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/object.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glint {

/// A rendered frame: scene-linear RGBA plus auxiliary layers, all row-major from the top row.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgba;    // 4 per pixel
    std::vector<float> albedo;  // 3 per pixel
    std::vector<float> normal;  // 3 per pixel, unit shading normal of the first hit (or 0)
    std::vector<float> depth;   // 1 per pixel, camera-ray t of the first hit (infinity: none)
    std::vector<float> spp;     // 1 per pixel, the samples it took (fewer with noise_target)
};

struct RenderMetadata {
    std::string software;  // "Glint " GLINT_VERSION_STRING
    std::string sceneFile;
    std::string integrator;
    int spp = 1;
    uint64_t seed = 0;
    double renderSeconds = 0;
};

class GLINT_API Output : public Object {
  public:
    /// Throws glint::Error if `path` cannot be written in any format this output knows. Called
    /// before rendering so that a bad name fails fast.
    virtual void checkPath(const std::string& path) const = 0;
    /// Writes the image. Must never leave a truncated file at `path` or replace an existing one
    /// unless the new file is complete: write through glint::AtomicFile (glint/files.h).
    /// Whether write() uses the albedo AOV (Image::albedo); when not, the render may skip
    /// computing it. The default says it does.
    virtual bool writesAlbedo() const { return true; }
    virtual void write(const Image& image, const RenderMetadata& meta,
                       const std::string& path) const = 0;
};

}  // namespace glint
