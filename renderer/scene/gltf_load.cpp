// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_load.h"

#include <glint/error.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

namespace glint::gltf {

namespace fs = std::filesystem;

void fail(const std::string& file, const std::string& message, const std::string& pointer) {
    throwError(FileLoc{file}, message + " at " + pointer);
}

std::string pointer(std::string_view array, size_t index) {
    // Appended piece by piece: GCC 12's -Wrestrict misreads the chained operator+ here.
    std::string p = "/";
    p.append(array).append("/").append(std::to_string(index));
    return p;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

bool isSupportedExtension(std::string_view name) {
    // KHR_mesh_quantization only widens the component types allowed for attributes, and every
    // component type is read.
    constexpr std::array<std::string_view, 9> kSupported = {
        "KHR_lights_punctual",        "KHR_materials_ior",
        "KHR_materials_transmission", "KHR_materials_emissive_strength",
        "EXT_mesh_gpu_instancing",    "KHR_mesh_quantization",
        "KHR_texture_transform",      "KHR_materials_specular",
        "KHR_materials_clearcoat"};
    for (std::string_view s : kSupported)
        if (s == name) return true;
    return false;
}

namespace {

// The GLB container (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header (magic, version,
// total length) and chunks of (length, type, data), the first of them JSON.
constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr size_t kGlbHeaderBytes = 12, kChunkHeaderBytes = 8;

uint32_t readU32(const std::vector<unsigned char>& bytes, size_t at) {
    // Little-endian by the spec, whatever the host.
    return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
           uint32_t(bytes[at + 3]) << 24;
}

std::vector<unsigned char> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throwError(FileLoc{path}, std::string("cannot open: ") + std::strerror(errno));
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The JSON chunk of a .glb, after checking the container's structure (tinygltf's own checks say
// only "Invalid glTF binary"); `binBytes` is the size of the BIN chunk, if there is one.
std::string_view glbJson(const std::vector<unsigned char>& bytes, const std::string& path,
                         std::optional<uint64_t>* binBytes) {
    auto bad = [&](const std::string& message) { throwError(FileLoc{path}, message); };
    if (bytes.size() < kGlbHeaderBytes + kChunkHeaderBytes)
        bad("truncated: " + std::to_string(bytes.size()) +
            " bytes is less than a .glb header and its JSON chunk header");
    if (readU32(bytes, 0) != kGlbMagic) bad("not a binary glTF file (no 'glTF' magic)");
    if (uint32_t version = readU32(bytes, 4); version != 2)
        bad("binary glTF version " + std::to_string(version) + " (only 2 is read)");
    uint64_t length = readU32(bytes, 8);
    if (length > bytes.size())
        bad("truncated: the header says " + std::to_string(length) + " bytes, the file has " +
            std::to_string(bytes.size()));
    if (length < bytes.size())
        bad("the header says " + std::to_string(length) + " bytes, the file has " +
            std::to_string(bytes.size()));
    uint64_t at = kGlbHeaderBytes;
    std::string_view json;
    for (int chunk = 0; at < length; ++chunk) {
        if (at + kChunkHeaderBytes > length)
            bad("truncated: chunk " + std::to_string(chunk) + " has no complete header");
        uint64_t size = readU32(bytes, size_t(at));
        uint32_t type = readU32(bytes, size_t(at) + 4);
        if (at + kChunkHeaderBytes + size > length)
            bad("truncated: chunk " + std::to_string(chunk) + " needs " + std::to_string(size) +
                " bytes, " + std::to_string(length - at - kChunkHeaderBytes) + " are left");
        if (chunk == 0 && type != kChunkJson) bad("the first chunk is not JSON");
        if (chunk == 1 && type != kChunkBin) bad("the second chunk is not BIN");
        if (chunk == 0)
            json = {reinterpret_cast<const char*>(bytes.data() + at + kChunkHeaderBytes),
                    size_t(size)};
        if (chunk == 1) *binBytes = size;
        at += kChunkHeaderBytes + size;
    }
    return json;
}

std::string decodeUri(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '%' && i + 2 < s.size() &&
            std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
            out += char(std::stoi(s.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// Where tinygltf may read files: the model's folder, or anywhere when external files are
// allowed. tinygltf joins each URI to the search paths "" and "."; resolving relative paths here,
// against the model's folder, keeps it from falling back to the working directory.
struct FileAccess {
    fs::path folder;
    bool allowExternal = false;
};

bool inside(const fs::path& path, const fs::path& folder) {
    fs::path rel = path.lexically_normal().lexically_relative(folder);
    return !rel.empty() && *rel.begin() != "..";
}

std::string expandPath(const std::string& path, void* user) {
    const auto* access = static_cast<const FileAccess*>(user);
    fs::path p(path);
    return (p.is_absolute() ? p : access->folder / p).lexically_normal().string();
}

bool fileExists(const std::string& path, void* user) {
    const auto* access = static_cast<const FileAccess*>(user);
    if (!access->allowExternal && !inside(path, access->folder)) return false;
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

// Images are kept as the file's bytes, not decoded: OpenImageIO reads them when the texture is
// made (scene/gltf_textures.cpp). A missing file is tinygltf's warning, and no bytes.
bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
    if (bytes && size > 0) image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// A URI that names a file outside the model's folder: an absolute path, one that climbs out with
// "..", or another scheme than data: (http:, file:).
void checkUri(const nlohmann::json& uri, const std::string& ptr, const std::string& path,
              const FileAccess& access) {
    if (!uri.is_string() || access.allowExternal) return;
    const std::string& text = uri.get_ref<const std::string&>();
    if (text.rfind("data:", 0) == 0) return;
    size_t colon = text.find(':'), slash = text.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
        fail(path, "URI '" + text + "' is not a relative file name or a data: URI", ptr);
    fs::path file(decodeUri(text));
    if (file.is_absolute() || !inside(access.folder / file, access.folder))
        fail(path,
             "URI '" + text +
                 "' names a file outside the model's folder (--allow-external-files reads it)",
             ptr);
}

// `binBytes`: a .glb's BIN chunk size (nullopt for .gltf or a .glb without one).
void checkJson(std::string_view text, const std::string& path, const FileAccess& access,
               bool binary, std::optional<uint64_t> binBytes) {
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        std::string what = e.what();
        // nlohmann's messages start with "[json.exception.parse_error.101] ".
        if (size_t end = what.find("] "); what.rfind("[json.", 0) == 0 && end != std::string::npos)
            what = what.substr(end + 2);
        throwError(FileLoc{path}, "invalid JSON: " + what);
    }
    if (!root.is_object()) throwError(FileLoc{path}, "a glTF file is a JSON object");
    if (auto it = root.find("extensionsRequired"); it != root.end() && it->is_array())
        for (size_t i = 0; i < it->size(); ++i) {
            const nlohmann::json& name = (*it)[i];
            if (name.is_string() && !isSupportedExtension(name.get<std::string>()))
                fail(path,
                     "the file requires extension '" + name.get<std::string>() +
                         "', which Glint does not support",
                     "/extensionsRequired/" + std::to_string(i));
        }
    for (const char* array : {"buffers", "images"}) {
        auto it = root.find(array);
        if (it == root.end() || !it->is_array()) continue;
        for (size_t i = 0; i < it->size(); ++i)
            if (const nlohmann::json& item = (*it)[i]; item.is_object() && item.contains("uri"))
                checkUri(item["uri"], pointer(array, i) + "/uri", path, access);
    }
    // The first buffer of a .glb without a URI is the BIN chunk, which must hold it.
    if (auto it = root.find("buffers"); binary && it != root.end() && it->is_array() &&
                                        !it->empty() && (*it)[0].is_object() &&
                                        !(*it)[0].contains("uri")) {
        const nlohmann::json& length = (*it)[0].value("byteLength", nlohmann::json());
        if (!binBytes) fail(path, "the file has no BIN chunk for the buffer", "/buffers/0");
        if (length.is_number_unsigned() && length.get<uint64_t>() > *binBytes)
            fail(path,
                 "byteLength " + std::to_string(length.get<uint64_t>()) + ": the BIN chunk has " +
                     std::to_string(*binBytes) + " bytes",
                 "/buffers/0/byteLength");
    }
}

// tinygltf ends each message with a newline; a message may hold several.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) out.push_back(line);
    return out;
}

}  // namespace

std::string urlDecode(const std::string& s) {
    return decodeUri(s);
}

bool isDataUri(const std::string& uri) {
    return uri.rfind("data:", 0) == 0;
}

tinygltf::Model load(const std::string& path, const LoadOptions& options) {
    FileAccess access{fs::absolute(path).parent_path().lexically_normal(),
                      options.allowExternalFiles};
    std::vector<unsigned char> bytes = readBytes(path);
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    bool binary = ext == ".glb";
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throwError(FileLoc{path}, "files of 4 GiB or more are not read");
    std::optional<uint64_t> binBytes;
    std::string_view json =
        binary ? glbJson(bytes, path, &binBytes)
               : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    checkJson(json, path, access, binary, binBytes);

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&fileExists, &expandPath, &tinygltf::ReadWholeFile, nullptr, &access});
    loader.SetImageLoader(&keepImageBytes, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    // The search path is empty: expandPath resolves relative URIs against the model's folder.
    bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(),
                                                   static_cast<unsigned int>(bytes.size()), "")
                     : loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                  static_cast<unsigned int>(json.size()), "");
    if (options.warn)
        for (const std::string& w : lines(warn)) options.warn(w);
    std::vector<std::string> errors = lines(err);
    if (!ok || !errors.empty()) {
        std::string message;
        for (const std::string& e : errors) message += (message.empty() ? "" : "; ") + e;
        throwError(FileLoc{path}, message.empty() ? "tinygltf could not read the file" : message);
    }
    return model;
}

}  // namespace glint::gltf
