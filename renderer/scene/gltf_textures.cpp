// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_textures.h"

#include "host/imageio.h"
#include "scene/gltf_load.h"

#include <glint/files.h>

#include <cstdio>
#include <filesystem>

namespace glint::gltf {

namespace {

namespace fs = std::filesystem;

void add(ObjectDesc& d, const char* name, ParamValue v) {
    d.params.add(name, d.loc, std::move(v));
}

// glTF's sampler wrap modes (WebGL enums) as the image texture's.
const char* wrapName(int mode, const std::string& file, const std::string& ptr) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_REPEAT:
            return "repeat";
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return "mirror";
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return "clamp";
        default:
            fail(file, "wrap mode " + std::to_string(mode) + " is not a glTF wrap mode", ptr);
    }
}

// The extension of an embedded image's file, from its MIME type (the image's or its data URI's).
std::string embeddedExtension(const tinygltf::Image& image) {
    std::string mime = image.mimeType;
    if (mime.empty() && isDataUri(image.uri))
        mime = image.uri.substr(5, image.uri.find_first_of(";,") - 5);
    if (mime == "image/png") return ".png";
    if (mime == "image/jpeg") return ".jpg";
    return ".img";  // OpenImageIO goes by the bytes when the extension names no format
}

uint64_t fnv1a(const std::vector<unsigned char>& bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

double numberIn(const tinygltf::Value& v, const std::string& file, const std::string& ptr) {
    if (!v.IsNumber()) fail(file, "must be a number", ptr);
    double x = v.GetNumberAsDouble();
    if (!std::isfinite(x)) fail(file, "must be finite", ptr);
    return x;
}

// A [x, y] array of KHR_texture_transform.
ParamValue pairIn(const tinygltf::Value& v, const std::string& file, const std::string& ptr,
                  const FileLoc& loc) {
    if (!v.IsArray() || v.ArrayLen() != 2) fail(file, "needs two numbers", ptr);
    const double xy[] = {numberIn(v.Get(0), file, ptr + "/0"),
                         numberIn(v.Get(1), file, ptr + "/1")};
    return ParamValue::ofNumbers(xy, loc);
}

}  // namespace

TextureImporter::TextureImporter(const tinygltf::Model& model, std::string file)
    : model_(model), file_(std::move(file)) {}

std::optional<std::string> TextureImporter::secondSetUse(const std::string& materialPtr) const {
    for (const std::string& slot : secondSetSlots_)
        if (slot.starts_with(materialPtr + "/")) return slot;
    return std::nullopt;
}

const std::string& TextureImporter::imageFile(size_t index) {
    if (auto it = imageFiles_.find(index); it != imageFiles_.end()) return it->second;
    const tinygltf::Image& image = model_.images[index];
    std::string ptr = pointer("images", index);
    fs::path path;
    if (image.bufferView >= 0 || isDataUri(image.uri)) {
        if (image.image.empty()) fail(file_, "the image has no data", ptr);
        char name[17];
        std::snprintf(name, sizeof name, "%016llx",
                      static_cast<unsigned long long>(fnv1a(image.image)));
        path = fs::path(cacheDirectory("gltf-images")) / (name + embeddedExtension(image));
        std::error_code ec;
        if (!fs::exists(path, ec)) writeFileAtomically(path.string(), image.image);
    } else if (!image.uri.empty()) {
        // Relative to the model (scene/gltf_load.cpp has refused URIs that leave its folder).
        fs::path uri(urlDecode(image.uri));
        path =
            (uri.is_absolute() ? uri : fs::absolute(file_).parent_path() / uri).lexically_normal();
        std::error_code ec;
        if (!fs::is_regular_file(path, ec))
            fail(file_, "the image file '" + path.string() + "' does not exist", ptr + "/uri");
    } else {
        fail(file_, "the image has neither a uri nor a bufferView", ptr);
    }
    // Opened here so that a corrupt image is reported at its pointer, not at the material.
    if (std::string why = imageio::probe(path.string()); !why.empty())
        fail(file_, "the image cannot be read: " + why, ptr);
    return imageFiles_[index] = path.string();
}

std::optional<ObjectDesc> TextureImporter::texture(int index, int texCoord,
                                                   const tinygltf::ExtensionMap& extensions,
                                                   const char* colourSpace,
                                                   const std::string& ptr) {
    if (index < 0) return std::nullopt;
    if (size_t(index) >= model_.textures.size())
        fail(file_, "texture " + std::to_string(index) + " does not exist", ptr + "/index");
    const tinygltf::Texture& tex = model_.textures[size_t(index)];
    std::string texPtr = pointer("textures", size_t(index));
    if (tex.source < 0 || size_t(tex.source) >= model_.images.size())
        fail(file_, "the texture has no image Glint can read", texPtr + "/source");

    ObjectDesc d;
    d.type = "image";
    d.loc = d.typeLoc = FileLoc{file_};
    add(d, "file", ParamValue::ofString(imageFile(size_t(tex.source)), d.loc));
    add(d, "colour_space", ParamValue::ofString(colourSpace, d.loc));
    if (tex.sampler >= 0) {
        if (size_t(tex.sampler) >= model_.samplers.size())
            fail(file_, "sampler " + std::to_string(tex.sampler) + " does not exist",
                 texPtr + "/sampler");
        const tinygltf::Sampler& s = model_.samplers[size_t(tex.sampler)];
        std::string sPtr = pointer("samplers", size_t(tex.sampler));
        add(d, "wrap_u", ParamValue::ofString(wrapName(s.wrapS, file_, sPtr + "/wrapS"), d.loc));
        add(d, "wrap_v", ParamValue::ofString(wrapName(s.wrapT, file_, sPtr + "/wrapT"), d.loc));
        if (s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
            add(d, "filter", ParamValue::ofString("closest", d.loc));
    }
    if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
        const tinygltf::Value& t = it->second;
        std::string tPtr = ptr + "/extensions/KHR_texture_transform";
        if (!t.IsObject()) fail(file_, "must be an object", tPtr);
        if (t.Has("offset"))
            add(d, "uv_offset", pairIn(t.Get("offset"), file_, tPtr + "/offset", d.loc));
        if (t.Has("scale"))
            add(d, "uv_scale", pairIn(t.Get("scale"), file_, tPtr + "/scale", d.loc));
        if (t.Has("rotation"))
            add(d, "uv_rotation",
                ParamValue::ofNumber(
                    numberIn(t.Get("rotation"), file_, tPtr + "/rotation") * 180 / kPiD, d.loc));
        if (t.Has("texCoord")) {
            double set = numberIn(t.Get("texCoord"), file_, tPtr + "/texCoord");
            if (set != 0 && set != 1) {
                char text[32];
                std::snprintf(text, sizeof text, "%g", set);
                fail(file_,
                     std::string("texCoord ") + text + ": only TEXCOORD_0 and TEXCOORD_1 are read",
                     tPtr + "/texCoord");
            }
            texCoord = int(set);
        }
    }
    if (texCoord != 0 && texCoord != 1)
        fail(file_,
             "texCoord " + std::to_string(texCoord) + ": only TEXCOORD_0 and TEXCOORD_1 are read",
             ptr + "/texCoord");
    if (texCoord == 1) {
        add(d, "uv_set", ParamValue::ofNumber(1, d.loc));
        secondSetSlots_.push_back(ptr);
    }
    return d;
}

}  // namespace glint::gltf
