// SPDX-License-Identifier: Apache-2.0
#include <glint/error.h>
#include <glint/files.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace glint {

namespace {

std::filesystem::path cacheRoot() {
    auto env = [](const char* name) -> const char* {
        const char* v = std::getenv(name);
        return v && *v ? v : nullptr;
    };
    if (const char* dir = env("GLINT_CACHE_DIR")) return dir;
    if (const char* xdg = env("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "glint";
    if (const char* home = env("HOME")) return std::filesystem::path(home) / ".cache" / "glint";
    std::error_code ec;
    std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
    return (ec ? std::filesystem::path("/tmp") : tmp) / "glint-cache";
}

}  // namespace

std::string cacheDirectory(const std::string& name) {
    std::filesystem::path dir = cacheRoot() / name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throwError(FileLoc{dir.string()}, "cannot create the cache directory: " +
                                              (ec ? ec.message() : std::string("not a directory")) +
                                              " (set GLINT_CACHE_DIR to a writable one)");
    return dir.string();
}

}  // namespace glint
