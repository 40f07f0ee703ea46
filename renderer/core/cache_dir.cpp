// SPDX-License-Identifier: Apache-2.0
#include <glint/error.h>
#include <glint/files.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace glint {

namespace {

const char* env(const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? v : nullptr;
}

std::filesystem::path temporaryRoot() {
    std::error_code ec;
    std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
    return (ec ? std::filesystem::path("/tmp") : tmp) / "glint-cache";
}

std::filesystem::path cacheRoot() {
    if (const char* dir = env("GLINT_CACHE_DIR")) return dir;
    if (const char* xdg = env("XDG_CACHE_HOME")) return std::filesystem::path(xdg) / "glint";
    if (const char* home = env("HOME")) return std::filesystem::path(home) / ".cache" / "glint";
    return temporaryRoot();
}

bool makeDirectory(const std::filesystem::path& dir, std::error_code* ec) {
    std::filesystem::create_directories(dir, *ec);
    return !*ec && std::filesystem::is_directory(dir);
}

}  // namespace

std::string cacheDirectory(const std::string& name) {
    std::filesystem::path dir = cacheRoot() / name;
    std::error_code ec;
    if (makeDirectory(dir, &ec)) return dir.string();
    // A home without a writable cache (a locked-down CI user) falls back to the temporary
    // directory; a GLINT_CACHE_DIR that cannot be made is the user's to fix.
    if (!env("GLINT_CACHE_DIR")) {
        std::error_code tmpEc;
        std::filesystem::path tmp = temporaryRoot() / name;
        if (makeDirectory(tmp, &tmpEc)) return tmp.string();
    }
    throwError(FileLoc{dir.string()}, "cannot create the cache directory: " +
                                          (ec ? ec.message() : std::string("not a directory")) +
                                          " (set GLINT_CACHE_DIR to a writable one)");
}

}  // namespace glint
