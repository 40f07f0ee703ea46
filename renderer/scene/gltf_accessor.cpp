// SPDX-License-Identifier: Apache-2.0
#include "scene/gltf_accessor.h"

#include "scene/gltf_load.h"

#include <glint/memory.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace glint::gltf {

namespace {

int componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;  // INT (5124) and DOUBLE are not glTF 2.0 component types
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return "SCALAR";
        case TINYGLTF_TYPE_VEC2:
            return "VEC2";
        case TINYGLTF_TYPE_VEC3:
            return "VEC3";
        case TINYGLTF_TYPE_VEC4:
            return "VEC4";
        case TINYGLTF_TYPE_MAT2:
            return "MAT2";
        case TINYGLTF_TYPE_MAT3:
            return "MAT3";
        case TINYGLTF_TYPE_MAT4:
            return "MAT4";
        default:
            return "unknown";
    }
}

template <typename T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);  // glTF data need not be aligned for the host
    return v;
}

// The spec's decoding of a component ("Animations", "Meshes": normalised integers map to [0, 1]
// unsigned, [-1, 1] signed, clamped at the most negative value).
double decode(const unsigned char* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            double c = load<int8_t>(p);
            return normalized ? std::max(c / 127.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            double c = load<uint8_t>(p);
            return normalized ? c / 255.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            double c = load<int16_t>(p);
            return normalized ? std::max(c / 32767.0, -1.0) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            double c = load<uint16_t>(p);
            return normalized ? c / 65535.0 : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return load<uint32_t>(p);
        default:
            return load<float>(p);
    }
}

// The most values (elements times components) an accessor without a buffer view may have: 2^25
// doubles, 256 MB. With a buffer view, the view's bytes bound the count instead.
constexpr size_t kMaxValuesWithoutView = size_t(1) << 25;

// Whether `count` elements of `elementBytes`, `stride` apart from `offset`, fit in `length`
// bytes, without overflowing on absurd counts.
bool fits(size_t offset, size_t stride, size_t count, size_t elementBytes, size_t length) {
    if (count == 0) return offset <= length;
    if (offset > length || elementBytes > length - offset) return false;
    size_t room = length - offset - elementBytes;
    return stride == 0 ? true : (count - 1) <= room / stride;
}

}  // namespace

void AccessorReader::fail(const std::string& message, const std::string& ptr) const {
    gltf::fail(file_, message, ptr);
}

const unsigned char* AccessorReader::viewBytes(int view, const std::string& from, size_t* length,
                                               size_t* stride) const {
    if (view < 0 || size_t(view) >= model_.bufferViews.size())
        fail("buffer view " + std::to_string(view) + " does not exist (the file has " +
                 std::to_string(model_.bufferViews.size()) + ")",
             from);
    const tinygltf::BufferView& bv = model_.bufferViews[size_t(view)];
    std::string ptr = pointer("bufferViews", size_t(view));
    if (bv.buffer < 0 || size_t(bv.buffer) >= model_.buffers.size())
        fail("buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
                 std::to_string(model_.buffers.size()) + ")",
             ptr + "/buffer");
    const std::vector<unsigned char>& data = model_.buffers[size_t(bv.buffer)].data;
    if (!fits(bv.byteOffset, 0, 1, bv.byteLength, data.size()))
        fail("bytes " + std::to_string(bv.byteOffset) + " to " +
                 std::to_string(bv.byteOffset + bv.byteLength) + " lie outside buffer " +
                 std::to_string(bv.buffer) + " (" + std::to_string(data.size()) + " bytes)",
             ptr);
    *length = bv.byteLength;
    *stride = bv.byteStride;
    return data.data() + bv.byteOffset;
}

AccessorData AccessorReader::read(int index, std::initializer_list<int> types,
                                  const std::string& from) const {
    if (index < 0 || size_t(index) >= model_.accessors.size())
        fail("accessor " + std::to_string(index) + " does not exist (the file has " +
                 std::to_string(model_.accessors.size()) + ")",
             from);
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    std::string ptr = pointer("accessors", size_t(index));
    if (std::find(types.begin(), types.end(), a.type) == types.end()) {
        std::string wanted;
        for (int t : types) wanted += (wanted.empty() ? "" : " or ") + std::string(typeName(t));
        fail(std::string("is ") + typeName(a.type) + ", but " + from + " needs " + wanted,
             ptr + "/type");
    }
    int bytes = componentBytes(a.componentType);
    if (bytes == 0)
        fail("componentType " + std::to_string(a.componentType) + " is not a glTF 2.0 type",
             ptr + "/componentType");
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail("only byte and short components can be normalized", ptr + "/normalized");
    if (a.count == 0) fail("count must be at least 1", ptr + "/count");

    AccessorData out;
    out.count = a.count;
    out.components = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    size_t comps = size_t(out.components), elementBytes = comps * size_t(bytes);
    if (a.count > std::vector<double>().max_size() / comps)
        fail("count " + std::to_string(a.count) + " is too large", ptr + "/count");
    // Decoded to doubles: a byte of the file may become eight, so a count its buffer vouches for
    // can still be past the budget.
    const std::string refused =
        memoryBudgetExceeded(bytesFor(uint64_t(a.count), comps * sizeof(double)),
                             "accessor " + std::to_string(index) + " (" + std::to_string(a.count) +
                                 " " + typeName(a.type) + " elements, decoded to doubles)");
    if (!refused.empty()) fail(refused, ptr + "/count");
    auto readElements = [&](const unsigned char* src, size_t stride, size_t count, double* dst) {
        for (size_t e = 0; e < count; ++e)
            for (size_t c = 0; c < comps; ++c)
                dst[e * comps + c] =
                    decode(src + e * stride + c * size_t(bytes), a.componentType, a.normalized);
    };
    if (a.bufferView >= 0) {
        size_t length, stride;
        const unsigned char* view = viewBytes(a.bufferView, ptr + "/bufferView", &length, &stride);
        if (stride != 0 && stride < elementBytes)
            fail("byteStride " + std::to_string(stride) + " is less than one element (" +
                     std::to_string(elementBytes) + " bytes) of accessor " + std::to_string(index),
                 pointer("bufferViews", size_t(a.bufferView)) + "/byteStride");
        // The spec's alignment rules (glTF 2.0, "Data Alignment"): data read at any other offset
        // is not what the exporter wrote.
        size_t start = model_.bufferViews[size_t(a.bufferView)].byteOffset + a.byteOffset;
        if (a.byteOffset % size_t(bytes) != 0 || start % size_t(bytes) != 0)
            fail("byteOffset " + std::to_string(a.byteOffset) + " (byte " + std::to_string(start) +
                     " of the buffer) is not a multiple of the " + std::to_string(bytes) +
                     "-byte component size",
                 ptr + "/byteOffset");
        if (stride % size_t(bytes) != 0)
            fail("byteStride " + std::to_string(stride) + " is not a multiple of the " +
                     std::to_string(bytes) + "-byte component size of accessor " +
                     std::to_string(index),
                 pointer("bufferViews", size_t(a.bufferView)) + "/byteStride");
        if (stride == 0) stride = elementBytes;
        if (!fits(a.byteOffset, stride, a.count, elementBytes, length))
            fail(std::to_string(a.count) + " elements of " + std::to_string(elementBytes) +
                     " bytes, " + std::to_string(stride) + " apart from byte " +
                     std::to_string(a.byteOffset) + ", do not fit in buffer view " +
                     std::to_string(a.bufferView) + " (" + std::to_string(length) + " bytes)",
                 ptr);
        // Allocated only now that the file's own bytes vouch for the count.
        out.values.assign(a.count * comps, 0.0);
        readElements(view + a.byteOffset, stride, a.count, out.values.data());
    } else {
        // An accessor without a buffer view is zeros, unless sparse values replace some: its
        // count is backed by no data, so it is held to a fixed bound before allocation.
        if (a.count > kMaxValuesWithoutView / comps)
            fail("count " + std::to_string(a.count) +
                     " of an accessor without a bufferView is above Glint's limit of " +
                     std::to_string(kMaxValuesWithoutView / comps) + " " + typeName(a.type) +
                     " elements",
                 ptr + "/count");
        out.values.assign(a.count * comps, 0.0);
    }
    if (a.sparse.isSparse) {
        std::string sp = ptr + "/sparse";
        if (a.sparse.count < 1 || size_t(a.sparse.count) > a.count)
            fail("sparse count " + std::to_string(a.sparse.count) + " must be from 1 to " +
                     std::to_string(a.count),
                 sp + "/count");
        size_t n = size_t(a.sparse.count);
        int indexType = a.sparse.indices.componentType;
        int indexBytes = componentBytes(indexType);
        if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail("sparse indices must be unsigned byte, short or int",
                 sp + "/indices/componentType");
        size_t length, stride;
        const unsigned char* iview =
            viewBytes(a.sparse.indices.bufferView, sp + "/indices/bufferView", &length, &stride);
        if (a.sparse.indices.byteOffset < 0 ||
            !fits(size_t(a.sparse.indices.byteOffset), size_t(indexBytes), n, size_t(indexBytes),
                  length))
            fail(std::to_string(n) + " sparse indices do not fit in buffer view " +
                     std::to_string(a.sparse.indices.bufferView),
                 sp + "/indices");
        const unsigned char* vview =
            viewBytes(a.sparse.values.bufferView, sp + "/values/bufferView", &length, &stride);
        if (a.sparse.values.byteOffset < 0 ||
            !fits(size_t(a.sparse.values.byteOffset), elementBytes, n, elementBytes, length))
            fail(std::to_string(n) + " sparse values do not fit in buffer view " +
                     std::to_string(a.sparse.values.bufferView),
                 sp + "/values");
        iview += a.sparse.indices.byteOffset;
        vview += a.sparse.values.byteOffset;
        double previous = -1;
        for (size_t k = 0; k < n; ++k) {
            double target = decode(iview + k * size_t(indexBytes), indexType, false);
            // Strictly increasing, by the spec: each element is replaced once.
            if (target <= previous || target >= double(a.count))
                fail("sparse index " + std::to_string(size_t(target)) + " (entry " +
                         std::to_string(k) + ") must increase and be below count " +
                         std::to_string(a.count),
                     sp + "/indices");
            previous = target;
            readElements(vview + k * elementBytes, elementBytes, 1,
                         out.values.data() + size_t(target) * comps);
        }
    }
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        for (size_t i = 0; i < out.values.size(); ++i)
            if (!std::isfinite(out.values[i]))
                fail("element " + std::to_string(i / comps) + " (read by " + from +
                         ") is not finite (" + std::to_string(out.values[i]) + ")",
                     ptr);
    return out;
}

std::vector<double> AccessorReader::readIndices(int index, size_t vertexCount,
                                                const std::string& from) const {
    AccessorData d = read(index, {TINYGLTF_TYPE_SCALAR}, from);
    const tinygltf::Accessor& a = model_.accessors[size_t(index)];
    std::string ptr = pointer("accessors", size_t(index));
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail("indices must be unsigned byte, short or int", ptr + "/componentType");
    if (a.normalized) fail("indices cannot be normalized", ptr + "/normalized");
    for (size_t i = 0; i < d.values.size(); ++i)
        if (d.values[i] >= double(vertexCount))
            fail("index " + std::to_string(size_t(d.values[i])) + " (entry " + std::to_string(i) +
                     ") is out of range for " + std::to_string(vertexCount) +
                     " vertices (read by " + from + ")",
                 ptr);
    return std::move(d.values);
}

}  // namespace glint::gltf
