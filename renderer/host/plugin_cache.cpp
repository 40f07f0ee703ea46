// SPDX-License-Identifier: Apache-2.0
#include "host/plugin_cache.h"

#include <glint/error.h>
#include <glint/files.h>
#include <glint/version.h>

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <fstream>

namespace glint {

namespace {

using nlohmann::json;

// The host's layout of what it caches: a cache written by another build of the host (another
// version, ABI or ParamSpec layout) is another file, never misread.
std::string hostKey() {
    return std::string(GLINT_VERSION_STRING) + " abi " + std::to_string(GLINT_ABI_MAJOR) + "." +
           std::to_string(GLINT_ABI_MINOR) + " spec " + std::to_string(sizeof(ParamSpec)) +
           " kinds " + std::to_string(kKindCount);
}

uint64_t fnv1a(const std::string& s) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
    return h;
}

json optionalString(const std::optional<std::string>& s) {
    return s ? json(*s) : json(nullptr);
}

std::optional<std::string> optionalFrom(const json& j) {
    if (j.is_null()) return std::nullopt;
    return j.get<std::string>();
}

json toJson(const CachedPlugin& p) {
    json j = {{"device", p.stamp.device},    {"inode", p.stamp.inode}, {"size", p.stamp.size},
              {"mtime_ns", p.stamp.mtimeNs}, {"refusal", p.refusal},   {"name", p.name},
              {"version", p.version},        {"types", json::array()}};
    for (const CachedType& t : p.types) {
        json params = json::array();
        for (const CachedParam& s : t.params)
            params.push_back({{"name", s.name},
                              {"type", uint32_t(s.type)},
                              {"default", optionalString(s.defaultJson)},
                              {"doc", optionalString(s.doc)}});
        j["types"].push_back({{"kind", uint32_t(t.kind)},
                              {"name", t.name},
                              {"doc", optionalString(t.doc)},
                              {"params", std::move(params)}});
    }
    return j;
}

// Throws (nlohmann's exceptions, or std::runtime_error) on anything but what toJson writes.
CachedPlugin fromJson(const json& j) {
    CachedPlugin p;
    p.stamp = {j.at("device").get<uint64_t>(), j.at("inode").get<uint64_t>(),
               j.at("size").get<uint64_t>(), j.at("mtime_ns").get<int64_t>()};
    p.refusal = j.at("refusal").get<std::string>();
    p.name = j.at("name").get<std::string>();
    p.version = j.at("version").get<std::string>();
    for (const json& jt : j.at("types")) {
        CachedType t;
        uint32_t kind = jt.at("kind").get<uint32_t>();
        if (kind >= kKindCount) throw std::runtime_error("kind out of range");
        t.kind = Kind(kind);
        t.name = jt.at("name").get<std::string>();
        t.doc = optionalFrom(jt.at("doc"));
        for (const json& js : jt.at("params")) {
            uint32_t type = js.at("type").get<uint32_t>();
            // The last ParamType: a newer one is a cache this build cannot read.
            if (type > uint32_t(ParamType::ReferenceArray))
                throw std::runtime_error("type out of range");
            t.params.push_back({js.at("name").get<std::string>(), ParamType(type),
                                optionalFrom(js.at("default")), optionalFrom(js.at("doc"))});
        }
        p.types.push_back(std::move(t));
    }
    return p;
}

std::optional<std::string> optionalText(const char* s) {
    if (!s) return std::nullopt;
    return std::string(s);
}

}  // namespace

std::optional<FileStamp> stampOf(const std::string& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) return std::nullopt;
    return FileStamp{uint64_t(st.st_dev), uint64_t(st.st_ino), uint64_t(st.st_size),
                     int64_t(st.st_mtim.tv_sec) * 1000000000 + int64_t(st.st_mtim.tv_nsec)};
}

CachedPlugin describePlugin(const PluginInfo& info, const FileStamp& stamp) {
    CachedPlugin p;
    p.stamp = stamp;
    p.name = info.name;
    p.version = info.version;
    for (uint32_t i = 0; i < info.typeCount; ++i) {
        const TypeDescriptor& t = *reinterpret_cast<const TypeDescriptor*>(
            reinterpret_cast<const char*>(info.types) + size_t(i) * info.typeDescriptorSize);
        CachedType ct{t.kind, t.name, optionalText(t.doc), {}};
        for (uint32_t k = 0; k < t.paramCount; ++k) {
            const ParamSpec& s = *reinterpret_cast<const ParamSpec*>(
                reinterpret_cast<const char*>(t.params) + size_t(k) * t.paramSpecSize);
            ct.params.push_back({s.name, s.type, optionalText(s.defaultJson), optionalText(s.doc)});
        }
        p.types.push_back(std::move(ct));
    }
    return p;
}

PluginCache::PluginCache(const std::string& entry) {
    try {
        char name[40];
        std::snprintf(name, sizeof name, "%016llx.json",
                      static_cast<unsigned long long>(fnv1a(entry + "\n" + hostKey())));
        path_ = cacheDirectory("plugins") + "/" + name;
    } catch (const Error&) {
        return;  // no cache directory: every module is opened
    }
    std::ifstream in(path_, std::ios::binary);
    if (!in) return;
    try {
        json j = json::parse(in);
        if (j.at("host").get<std::string>() != hostKey()) return;
        for (const auto& [file, plugin] : j.at("plugins").items())
            entries_[file] = fromJson(plugin);
    } catch (const std::exception&) {
        entries_.clear();  // corrupt or foreign: rebuilt from the modules
        dirty_ = true;
    }
}

const CachedPlugin* PluginCache::find(const std::string& file, const FileStamp& stamp) {
    auto it = entries_.find(file);
    if (it == entries_.end() || !(it->second.stamp == stamp)) return nullptr;
    used_[file] = true;
    return &it->second;
}

void PluginCache::put(const std::string& file, CachedPlugin plugin) {
    entries_[file] = std::move(plugin);
    used_[file] = true;
    dirty_ = true;
}

void PluginCache::save() {
    if (path_.empty()) return;
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (used_.count(it->first)) {
            ++it;
        } else {
            it = entries_.erase(it);
            dirty_ = true;
        }
    }
    if (!dirty_) return;
    json plugins = json::object();
    for (const auto& [file, plugin] : entries_) plugins[file] = toJson(plugin);
    std::string text = json{{"host", hostKey()}, {"plugins", std::move(plugins)}}.dump();
    try {
        writeFileAtomically(path_, std::vector<unsigned char>(text.begin(), text.end()));
        dirty_ = false;
    } catch (const Error&) {
        // A read-only cache: the next run opens the modules again.
    }
}

}  // namespace glint
