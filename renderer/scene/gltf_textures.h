// SPDX-License-Identifier: Apache-2.0
// glTF textures as Glint image textures: a material's texture slot (textureInfo) names a texture,
// which names an image and a sampler; KHR_texture_transform may move its coordinates. Images in
// files are read where they are; images embedded in a .glb or a data: URI are written once to
// the cache directory under a name made from their bytes. Every image is opened with
// OpenImageIO here, so that a missing or corrupt one is an error at its JSON pointer.
#pragma once

#include "scene/param_set.h"

#include <tiny_gltf.h>

#include <functional>
#include <map>
#include <optional>
#include <string>

namespace glint::gltf {

class TextureImporter {
  public:
    /// `warn` receives what is not applied (a texture set other than TEXCOORD_0), once each.
    TextureImporter(const tinygltf::Model& model, std::string file,
                    std::function<void(const std::string&)> warn);

    /// The image texture of a material's texture slot (`index` into textures, `texCoord`, the
    /// slot's extensions), whose values are in `colourSpace` ("sRGB" or "raw"); nullopt for an
    /// empty slot (index -1). `ptr` is the slot's JSON pointer, for messages.
    std::optional<ObjectDesc> texture(int index, int texCoord,
                                      const tinygltf::ExtensionMap& extensions,
                                      const char* colourSpace, const std::string& ptr);

  private:
    const std::string& imageFile(size_t index);

    const tinygltf::Model& model_;
    std::string file_;
    std::function<void(const std::string&)> warn_;
    std::map<size_t, std::string> imageFiles_;
    bool warnedTexCoord_ = false;
};

}  // namespace glint::gltf
