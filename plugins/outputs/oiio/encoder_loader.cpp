// SPDX-License-Identifier: Apache-2.0
// Opens glint_oiio_encoder.so (encoder_module.cpp) from the plugin's own folder on first use.
#include "image_files.h"

#include <glint/error.h>

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

namespace glint::outputs {

namespace {

using EncodeFn = decltype(&glint_oiio_encode_display);

EncodeFn encoder() {
    static std::mutex mutex;
    static EncodeFn encode = nullptr;
    std::lock_guard<std::mutex> lock(mutex);
    if (encode) return encode;
    // The module lies in oiio/ beside this plugin, in the build tree and the install tree alike
    // (a subfolder, so that the plugin host does not take it for a plugin).
    Dl_info self{};
    if (dladdr(reinterpret_cast<void*>(&encoder), &self) == 0 || !self.dli_fname)
        throw Error(FileLoc{}, "the oiio output cannot find its own module file");
    const std::string path =
        (std::filesystem::path(self.dli_fname).parent_path() / "oiio" / "glint_oiio_encoder.so")
            .string();
    // Never closed: OpenImageIO keeps process-wide state.
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw Error(FileLoc{path}, std::string("cannot load the oiio output's OpenImageIO "
                                               "module: ") +
                                       (why ? why : "unknown error"));
    }
    encode = reinterpret_cast<EncodeFn>(dlsym(handle, "glint_oiio_encode_display"));
    if (!encode) throw Error(FileLoc{path}, "glint_oiio_encode_display is missing");
    return encode;
}

}  // namespace

std::vector<unsigned char> encodeWithOpenImageIO(const DisplayImage& image,
                                                 const std::vector<Attribute>& attributes,
                                                 const std::string& path) {
    std::vector<unsigned char> bytes;
    std::string error;
    if (!encoder()(&image, &attributes, &bytes, &error))
        throw Error(FileLoc{path}, "OpenImageIO: " + error);
    return bytes;
}

}  // namespace glint::outputs
