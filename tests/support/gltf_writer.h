// SPDX-License-Identifier: Apache-2.0
// Small glTF 2.0 files written by tests: JSON built with nlohmann, one binary buffer, saved as
// .gltf (buffer beside it, or embedded as a data: URI) or as .glb. Values are known to the test,
// so what the importer reads can be checked exactly, and any field can be broken on purpose.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace glint::test {

class GltfWriter {
  public:
    static constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123,
                         kUnsignedInt = 5125, kFloat = 5126;

    nlohmann::json json;
    std::string bin;

    GltfWriter() {
        json["asset"] = {{"version", "2.0"}};
        json["buffers"] = nlohmann::json::array();
        json["bufferViews"] = nlohmann::json::array();
        json["accessors"] = nlohmann::json::array();
        json["meshes"] = nlohmann::json::array();
        json["nodes"] = nlohmann::json::array();
    }

    /// Appends `v`'s bytes (4-aligned) as a buffer view; returns its index.
    template <typename T>
    int view(const std::vector<T>& v, int byteStride = 0) {
        while (bin.size() % 4) bin.push_back('\0');
        size_t offset = bin.size();
        bin.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
        nlohmann::json bv = {
            {"buffer", 0}, {"byteOffset", offset}, {"byteLength", v.size() * sizeof(T)}};
        if (byteStride) bv["byteStride"] = byteStride;
        json["bufferViews"].push_back(bv);
        return int(json["bufferViews"].size()) - 1;
    }

    int accessor(int bufferView, int componentType, size_t count, const std::string& type,
                 size_t byteOffset = 0, bool normalized = false) {
        nlohmann::json a = {{"componentType", componentType}, {"count", count}, {"type", type}};
        if (bufferView >= 0) a["bufferView"] = bufferView;
        if (byteOffset) a["byteOffset"] = byteOffset;
        if (normalized) a["normalized"] = true;
        json["accessors"].push_back(a);
        return int(json["accessors"].size()) - 1;
    }

    /// A tightly packed accessor over new data.
    template <typename T>
    int data(const std::vector<T>& v, int componentType, const std::string& type, size_t components,
             bool normalized = false) {
        return accessor(view(v), componentType, v.size() / components, type, 0, normalized);
    }

    int positions(const std::vector<float>& xyz) { return data(xyz, kFloat, "VEC3", 3); }
    int indices(const std::vector<uint32_t>& i) { return data(i, kUnsignedInt, "SCALAR", 1); }

    /// A mesh of one triangle primitive; returns its index.
    int mesh(int position, int indexAccessor = -1,
             const nlohmann::json& extra = nlohmann::json::object()) {
        nlohmann::json prim = {{"attributes", {{"POSITION", position}}}};
        if (indexAccessor >= 0) prim["indices"] = indexAccessor;
        prim.update(extra);
        json["meshes"].push_back({{"primitives", {prim}}});
        return int(json["meshes"].size()) - 1;
    }

    int node(nlohmann::json n) {
        json["nodes"].push_back(std::move(n));
        return int(json["nodes"].size()) - 1;
    }

    void scene(const std::vector<int>& roots) {
        json["scenes"] = {{{"nodes", roots}}};
        json["scene"] = 0;
    }

    /// One triangle in z = 0 (vertices (0,0,0), (1,0,0), (0,1,0)) on one node.
    static GltfWriter triangle() {
        GltfWriter w;
        int p = w.positions({0, 0, 0, 1, 0, 0, 0, 1, 0});
        int i = w.indices({0, 1, 2});
        w.node({{"mesh", w.mesh(p, i)}});
        w.scene({0});
        return w;
    }

    /// `path` (.gltf) with the buffer in `path`.bin beside it, unless the JSON already names one.
    void writeGltf(const std::string& path) {
        nlohmann::json j = json;
        if (j["buffers"].empty())
            j["buffers"].push_back({{"byteLength", bin.size()}, {"uri", binName(path)}});
        std::ofstream(path + ".bin", std::ios::binary) << bin;
        std::ofstream(path, std::ios::binary) << j.dump(1);
    }

    /// The binary container: header, JSON chunk, BIN chunk (spec "Binary glTF Layout").
    std::string glb() const {
        nlohmann::json j = json;
        if (j["buffers"].empty()) j["buffers"].push_back({{"byteLength", bin.size()}});
        std::string text = j.dump();
        while (text.size() % 4) text.push_back(' ');
        std::string data = bin;
        while (data.size() % 4) data.push_back('\0');
        std::string out;
        auto u32 = [&](uint32_t v) {
            for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xff));
        };
        out += "glTF";
        u32(2);
        u32(uint32_t(12 + 8 + text.size() + 8 + data.size()));
        u32(uint32_t(text.size()));
        out += "JSON";
        out += text;
        u32(uint32_t(data.size()));
        out.append("BIN\0", 4);
        out += data;
        return out;
    }

    void writeGlb(const std::string& path) const { std::ofstream(path, std::ios::binary) << glb(); }

  private:
    static std::string binName(const std::string& path) {
        size_t slash = path.find_last_of('/');
        return (slash == std::string::npos ? path : path.substr(slash + 1)) + ".bin";
    }
};

}  // namespace glint::test
