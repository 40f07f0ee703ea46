// SPDX-License-Identifier: Apache-2.0
#include "render/checkpoint.h"

#include <glint/error.h>
#include <glint/files.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace glint {

namespace {

constexpr char kMagic[8] = {'G', 'L', 'I', 'N', 'T', 'S', 'T', 'A'};
constexpr char kEndMagic[8] = {'G', 'L', 'I', 'N', 'T', 'E', 'N', 'D'};
// Raised whenever the layout below changes; a file of another layout is refused by name.
constexpr uint32_t kFormat = 1;
constexpr size_t kTrailer = sizeof(uint64_t) + sizeof(kEndMagic);

class Writer {
  public:
    template <class T>
    void put(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    void put(const std::string& s) {
        put(uint64_t(s.size()));
        bytes.insert(bytes.end(), s.begin(), s.end());
    }
    template <class T>
    void putArray(const std::vector<T>& v) {
        put(uint64_t(v.size()));
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
    }
    std::vector<unsigned char> bytes;
};

class Reader {
  public:
    Reader(const std::vector<unsigned char>& bytes, size_t end, std::string path)
        : bytes_(bytes), end_(end), path_(std::move(path)) {}
    [[noreturn]] void fail(const std::string& what) const {
        throwError(FileLoc{path_}, "not a usable Glint checkpoint: " + what);
    }
    void need(uint64_t n, const char* what) const {
        if (n > end_ - at_)
            fail(std::string("it ends inside its ") + what + " (offset " + std::to_string(at_) +
                 " of " + std::to_string(end_) + " bytes)");
    }
    template <class T>
    T get(const char* what) {
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, &bytes_[at_], sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string getString(const char* what) {
        const auto n = get<uint64_t>(what);
        need(n, what);
        std::string s(reinterpret_cast<const char*>(&bytes_[at_]), size_t(n));
        at_ += size_t(n);
        return s;
    }
    template <class T>
    std::vector<T> getArray(const char* what, uint64_t expected) {
        const auto n = get<uint64_t>(what);
        if (n != expected)
            fail(std::string("its ") + what + " holds " + std::to_string(n) + " values, not " +
                 std::to_string(expected));
        need(n * sizeof(T), what);
        std::vector<T> v(static_cast<size_t>(n));
        std::memcpy(v.data(), &bytes_[at_], size_t(n) * sizeof(T));
        at_ += size_t(n) * sizeof(T);
        return v;
    }
    size_t at() const { return at_; }

  private:
    const std::vector<unsigned char>& bytes_;
    size_t end_, at_ = 0;
    std::string path_;
};

/// The settings as key -> line, for naming the first that differs.
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::string keyOf(const std::string& line) {
    return line.substr(0, line.find('='));
}

}  // namespace

uint64_t fnv1a(std::string_view bytes, uint64_t hash) {
    for (unsigned char c : bytes) {
        hash ^= c;
        hash *= 0x100000001b3ull;
    }
    return hash;
}

std::vector<unsigned char> encodeState(const RenderState& st) {
    Writer w;
    for (char c : kMagic) w.put(c);
    w.put(kFormat);
    w.put(st.version);
    w.put(st.sceneHash);
    w.put(st.settings);
    w.put(st.seed);
    w.put(int32_t(st.grid.width)), w.put(int32_t(st.grid.height));
    w.put(int32_t(st.grid.block)), w.put(int32_t(st.grid.margin));
    w.put(st.spp);
    w.put(uint8_t(st.adaptive));
    w.put(int32_t(st.window.x0)), w.put(int32_t(st.window.y0));
    w.put(int32_t(st.window.x1)), w.put(int32_t(st.window.y1));
    w.put(st.sampleBegin), w.put(st.sampleEnd);
    w.put(uint64_t(st.blocks.size()));
    for (const BlockRecord& r : st.blocks) {
        w.put(uint8_t((r.inJob ? 1 : 0) | (r.complete ? 2 : 0)));
        w.put(r.done);
        w.putArray(r.total);
        w.put(uint64_t(r.nodes.size()));
        for (const SampleNode& n : r.nodes) {
            w.put(int32_t(n.level));
            w.put(n.index);
            w.putArray(n.sums);
        }
        w.put(uint64_t(r.welford.size()));
        for (const PixelWelford& p : r.welford) {
            for (double m : p.mean) w.put(m);
            for (double m : p.m2) w.put(m);
            w.put(p.taken);
            w.put(p.stopped);
        }
    }
    const uint64_t hash =
        fnv1a(std::string_view(reinterpret_cast<const char*>(w.bytes.data()), w.bytes.size()));
    w.put(hash);
    for (char c : kEndMagic) w.put(c);
    return std::move(w.bytes);
}

RenderState decodeState(const std::vector<unsigned char>& bytes, const std::string& path) {
    Reader head(bytes, bytes.size(), path);
    if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
        head.fail("it does not begin as one (is it a checkpoint file?)");
    if (bytes.size() < sizeof(kMagic) + kTrailer ||
        std::memcmp(&bytes[bytes.size() - sizeof(kEndMagic)], kEndMagic, sizeof(kEndMagic)) != 0)
        head.fail("it is truncated (its end marker is missing; " + std::to_string(bytes.size()) +
                  " bytes)");
    const size_t body = bytes.size() - kTrailer;
    uint64_t stored;
    std::memcpy(&stored, &bytes[body], sizeof(stored));
    if (fnv1a(std::string_view(reinterpret_cast<const char*>(bytes.data()), body)) != stored)
        head.fail("its checksum does not match its contents (the file is damaged)");

    Reader in(bytes, body, path);
    for (size_t i = 0; i < sizeof(kMagic); ++i) in.get<char>("header");
    const auto format = in.get<uint32_t>("header");
    if (format != kFormat)
        in.fail("it has layout " + std::to_string(format) + ", this Glint reads layout " +
                std::to_string(kFormat));
    RenderState st;
    st.version = in.getString("version");
    st.sceneHash = in.get<uint64_t>("scene hash");
    st.settings = in.getString("settings");
    st.seed = in.get<uint64_t>("seed");
    st.grid.width = in.get<int32_t>("frame");
    st.grid.height = in.get<int32_t>("frame");
    st.grid.block = in.get<int32_t>("frame");
    st.grid.margin = in.get<int32_t>("frame");
    st.spp = in.get<uint32_t>("frame");
    st.adaptive = in.get<uint8_t>("frame") != 0;
    st.window.x0 = in.get<int32_t>("window");
    st.window.y0 = in.get<int32_t>("window");
    st.window.x1 = in.get<int32_t>("window");
    st.window.y1 = in.get<int32_t>("window");
    st.sampleBegin = in.get<uint32_t>("sample range");
    st.sampleEnd = in.get<uint32_t>("sample range");
    constexpr int kMaxSide = 1 << 16;
    if (st.grid.width < 1 || st.grid.height < 1 || st.grid.width > kMaxSide ||
        st.grid.height > kMaxSide || st.grid.block < 1 || st.grid.margin < 0 ||
        st.grid.margin > 16 || st.sampleBegin >= st.sampleEnd || st.sampleEnd > st.spp)
        in.fail("its frame is out of range");
    // In 64 bits: a 65536-pixel side in blocks of one has more blocks than an int counts.
    const uint64_t blocks = uint64_t(st.grid.blocksX()) * uint64_t(st.grid.blocksY());
    if (blocks > uint64_t(INT_MAX))
        in.fail("its frame has " + std::to_string(blocks) + " blocks, more than an int counts");
    const auto count = in.get<uint64_t>("block count");
    // Each block takes at least its header in the file: a count the file's bytes cannot hold is
    // refused before the records are allocated.
    constexpr uint64_t kBlockHeaderBytes = 1 + 4 + 8 + 8 + 8;
    if (count == uint64_t(st.grid.count())) in.need(size_t(count * kBlockHeaderBytes), "blocks");
    if (count != uint64_t(st.grid.count()))
        in.fail("it holds " + std::to_string(count) + " blocks, its frame has " +
                std::to_string(st.grid.count()));
    st.blocks.resize(size_t(count));
    for (int bi = 0; bi < st.grid.count(); ++bi) {
        BlockRecord& r = st.blocks[size_t(bi)];
        const BlockGeometry g = st.grid.at(bi);
        const auto flags = in.get<uint8_t>("block");
        r.inJob = flags & 1;
        r.complete = flags & 2;
        r.done = in.get<uint32_t>("block");
        const auto totalSize = in.get<uint64_t>("block total");
        if (totalSize != 0 && totalSize != g.nodeFloats())
            in.fail("block " + std::to_string(bi) + "'s total has the wrong size");
        in.need(totalSize * sizeof(float), "block total");
        r.total.resize(size_t(totalSize));
        for (float& f : r.total) f = in.get<float>("block total");
        const auto nodes = in.get<uint64_t>("block nodes");
        if (nodes > 64) in.fail("block " + std::to_string(bi) + " has too many nodes");
        for (uint64_t n = 0; n < nodes; ++n) {
            SampleNode node;
            node.level = in.get<int32_t>("node");
            node.index = in.get<uint32_t>("node");
            if (node.level < 0 || node.level > 31)
                in.fail("block " + std::to_string(bi) + " has a node of level " +
                        std::to_string(node.level));
            node.sums = in.getArray<float>("node sums", g.nodeFloats());
            r.nodes.push_back(std::move(node));
        }
        const auto welford = in.get<uint64_t>("pixel statistics");
        if (welford != 0 && welford != uint64_t(g.width) * uint64_t(g.height))
            in.fail("block " + std::to_string(bi) + "'s pixel statistics have the wrong size");
        in.need(welford * (6 * sizeof(double) + sizeof(int32_t) + 1), "pixel statistics");
        r.welford.resize(size_t(welford));
        for (PixelWelford& p : r.welford) {
            for (double& m : p.mean) m = in.get<double>("pixel statistics");
            for (double& m : p.m2) m = in.get<double>("pixel statistics");
            p.taken = in.get<int32_t>("pixel statistics");
            p.stopped = in.get<uint8_t>("pixel statistics");
        }
    }
    if (in.at() != body) in.fail("it has bytes after its last block");
    return st;
}

void writeState(const RenderState& state, const std::string& path) {
    writeFileAtomically(path, encodeState(state));
}

RenderState readState(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    const std::streamoff size = in ? std::streamoff(in.tellg()) : -1;
    if (size < 0) throwError(FileLoc{path}, "cannot open the checkpoint");
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!in) throwError(FileLoc{path}, "cannot read the checkpoint");
    return decodeState(bytes, path);
}

std::string identityMismatch(const RenderState& expected, const RenderState& found) {
    if (found.version != expected.version)
        return "it was written by Glint " + found.version + ", this is Glint " + expected.version;
    if (found.sceneHash != expected.sceneHash) {
        std::ostringstream s;
        s << std::hex << "it is of another scene (content hash " << found.sceneHash
          << ", this scene's " << expected.sceneHash << ")";
        return s.str();
    }
    if (found.settings != expected.settings) {
        const std::vector<std::string> a = lines(expected.settings), b = lines(found.settings);
        for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
            const std::string here = i < a.size() ? a[i] : "", there = i < b.size() ? b[i] : "";
            if (here != there)
                return "its settings differ: " + (there.empty() ? keyOf(here) + " unset" : there) +
                       " there, " + (here.empty() ? keyOf(there) + " unset" : here) + " here";
        }
    }
    return {};
}

}  // namespace glint
