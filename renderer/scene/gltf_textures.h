// SPDX-License-Identifier: Apache-2.0
// glTF textures as Glint image textures: a material's texture slot (textureInfo) names a texture,
// which names an image and a sampler; KHR_texture_transform may move its coordinates. Images in
// files are read where they are; images embedded in a .glb or a data: URI are written once to
// the cache directory under a name made from their bytes. Every image is opened with
// OpenImageIO here, so that a missing or corrupt one is an error at its JSON pointer.
#pragma once

#include "scene/param_set.h"

#include <tiny_gltf.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace glint::gltf {

class TextureImporter {
  public:
    TextureImporter(const tinygltf::Model& model, std::string file);

    /// The image texture of a material's texture slot (`index` into textures, `texCoord`, the
    /// slot's extensions), whose values are in `colourSpace` ("sRGB" or "raw"); nullopt for an
    /// empty slot (index -1). `ptr` is the slot's JSON pointer, for messages. texCoord 1 (or
    /// KHR_texture_transform's) looks the image up with the mesh's TEXCOORD_1 (`uv_set` 1);
    /// another set is an error there.
    std::optional<ObjectDesc> texture(int index, int texCoord,
                                      const tinygltf::ExtensionMap& extensions,
                                      const char* colourSpace, const std::string& ptr);

    /// The pointer of the first texture slot under `materialPtr` (/materials/N) that
    /// texture() gave TEXCOORD_1, if any: a primitive of that material needs the set.
    std::optional<std::string> secondSetUse(const std::string& materialPtr) const;

  private:
    const std::string& imageFile(size_t index);

    const tinygltf::Model& model_;
    std::string file_;
    std::map<size_t, std::string> imageFiles_;
    std::vector<std::string> secondSetSlots_;
};

}  // namespace glint::gltf
