// SPDX-License-Identifier: Apache-2.0
#include <glint/files.h>

#include <dlfcn.h>

#include <filesystem>

namespace glint {

std::string dataDirectory() {
    // The build tree mirrors the install tree: lib/libglint.so next to share/glint.
    std::filesystem::path lib = coreLibraryDirectory();
    std::filesystem::path prefix = lib;
    for (std::filesystem::path p(GLINT_LIB_SUBDIR); !p.empty() && p != "."; p = p.parent_path())
        prefix = prefix.parent_path();
    return (prefix / GLINT_DATA_SUBDIR).string();
}

std::string coreLibraryDirectory() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&coreLibraryDirectory), &info) == 0 || !info.dli_fname)
        return {};
    return std::filesystem::weakly_canonical(info.dli_fname).parent_path().string();
}

}  // namespace glint
