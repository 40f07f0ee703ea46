// SPDX-License-Identifier: Apache-2.0
#include <glint/files.h>

#include <dlfcn.h>

#include <filesystem>

namespace glint {

// Both are worked out once per process: the library does not move while it is loaded, and
// resolving its path (a dladdr and a filesystem walk) is asked for by every output and every
// plugin search.

std::string dataDirectory() {
    static const std::string directory = [] {
        // The build tree mirrors the install tree: lib/libglint.so next to share/glint.
        std::filesystem::path prefix = coreLibraryDirectory();
        for (std::filesystem::path p(GLINT_LIB_SUBDIR); !p.empty() && p != "."; p = p.parent_path())
            prefix = prefix.parent_path();
        return (prefix / GLINT_DATA_SUBDIR).string();
    }();
    return directory;
}

std::string coreLibraryDirectory() {
    static const std::string directory = []() -> std::string {
        Dl_info info{};
        if (dladdr(reinterpret_cast<void*>(&coreLibraryDirectory), &info) == 0 || !info.dli_fname)
            return {};
        return std::filesystem::weakly_canonical(info.dli_fname).parent_path().string();
    }();
    return directory;
}

}  // namespace glint
