// SPDX-License-Identifier: Apache-2.0
#include "host/imageio.h"

#include "imageio/imageio_module.h"

#include <glint/error.h>
#include <glint/files.h>

#include <dlfcn.h>

#include <array>
#include <filesystem>
#include <mutex>

namespace glint::imageio {

namespace {

using ProbeFn = decltype(&glint_imageio_probe);
using BoundCacheFn = decltype(&glint_imageio_bound_cache);
using CacheBoundFn = decltype(&glint_imageio_cache_bound);
using EncodeExrFn = decltype(&glint_imageio_encode_exr);
using FreeFn = decltype(&glint_imageio_free);

struct Module {
    ProbeFn probe = nullptr;
    BoundCacheFn boundCache = nullptr;
    CacheBoundFn cacheBound = nullptr;
    EncodeExrFn encodeExr = nullptr;
    FreeFn free = nullptr;
};

// Beside the core library in lib/glint, in the install tree as in the build tree; the build
// tree's copy also serves programs that link the engine from elsewhere (the tests).
std::string modulePath() {
    std::string libDir = coreLibraryDirectory();
    std::error_code ec;
    if (!libDir.empty()) {
        std::filesystem::path p = std::filesystem::path(libDir) / "glint" / "glint_imageio.so";
        if (std::filesystem::is_regular_file(p, ec)) return p.string();
    }
    return GLINT_BUILD_IMAGEIO_MODULE;
}

const Module& module() {
    static std::mutex mutex;
    static Module loaded;
    std::lock_guard<std::mutex> lock(mutex);
    if (loaded.probe) return loaded;
    std::string path = modulePath();
    // Never closed: OpenImageIO's shared cache lives as long as the process.
    void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throwError(FileLoc{path},
                   std::string("cannot load the image module: ") + (why ? why : "unknown error"));
    }
    auto probe = reinterpret_cast<ProbeFn>(dlsym(handle, "glint_imageio_probe"));
    auto boundCache = reinterpret_cast<BoundCacheFn>(dlsym(handle, "glint_imageio_bound_cache"));
    auto cacheBound = reinterpret_cast<CacheBoundFn>(dlsym(handle, "glint_imageio_cache_bound"));
    auto encodeExr = reinterpret_cast<EncodeExrFn>(dlsym(handle, "glint_imageio_encode_exr"));
    auto release = reinterpret_cast<FreeFn>(dlsym(handle, "glint_imageio_free"));
    if (!probe || !boundCache || !cacheBound || !encodeExr || !release)
        throwError(FileLoc{path}, "the image module lacks its entry points");
    loaded.boundCache = boundCache;
    loaded.cacheBound = cacheBound;
    loaded.encodeExr = encodeExr;
    loaded.free = release;
    loaded.probe = probe;
    return loaded;
}

}  // namespace

std::string probe(const std::string& path) {
    std::array<char, 1024> message{};
    if (module().probe(path.c_str(), message.data(), message.size())) return {};
    return message.data();
}

void boundTextureCache(int megabytes) {
    // RTLD_NOLOAD only looks: it loads nothing, and a library already loaded is one shared
    // instance whoever opened it, so its cache is the one the plugins read through.
    void* oiio = dlopen(GLINT_OIIO_SONAME, RTLD_LAZY | RTLD_NOLOAD);
    if (!oiio) return;
    dlclose(oiio);  // drops only the reference RTLD_NOLOAD added
    module().boundCache(float(megabytes));
}

float textureCacheBound() {
    return module().cacheBound();
}

std::vector<unsigned char> encodeExr(
    int width, int height, const std::vector<std::string>& channels,
    const std::vector<float>& pixels,
    const std::vector<std::pair<std::string, std::string>>& attributes, const std::string& path) {
    std::vector<const char*> names, keys, values;
    for (const std::string& c : channels) names.push_back(c.c_str());
    for (const auto& [k, v] : attributes) {
        keys.push_back(k.c_str());
        values.push_back(v.c_str());
    }
    const Module& m = module();
    unsigned char* bytes = nullptr;
    size_t size = 0;
    std::array<char, 1024> message{};
    if (!m.encodeExr(width, height, int(names.size()), names.data(), pixels.data(),
                     int(keys.size()), keys.data(), values.data(), &bytes, &size, message.data(),
                     message.size()))
        throwError(FileLoc{path}, std::string("OpenImageIO: ") + message.data());
    std::vector<unsigned char> out(bytes, bytes + size);
    m.free(bytes);
    return out;
}

}  // namespace glint::imageio
