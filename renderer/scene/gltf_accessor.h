// SPDX-License-Identifier: Apache-2.0
// glTF accessors as numbers: every component type, normalised integers, strided and interleaved
// buffer views, sparse substitution. Nothing is read before it is known to lie inside its buffer,
// so a malformed file is an error at the JSON pointer of the offending accessor or buffer view,
// never a read out of bounds.
#pragma once

#include <tiny_gltf.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace glint::gltf {

struct AccessorData {
    size_t count = 0;
    /// Numbers per element: 1 (SCALAR) to 4 (VEC4).
    int components = 0;
    /// count * components numbers, element after element.
    std::vector<double> values;
};

class AccessorReader {
  public:
    AccessorReader(const tinygltf::Model& model, std::string file)
        : model_(model), file_(std::move(file)) {}

    /// Accessor `index`, which must be of one of `types` (TINYGLTF_TYPE_VEC3, ...); `from` is
    /// the JSON pointer of the reference ("/meshes/0/primitives/1/attributes/POSITION"), for
    /// messages. Normalised integers become the floats the spec maps them to; floats must be
    /// finite.
    AccessorData read(int index, std::initializer_list<int> types, const std::string& from) const;

    /// Accessor `index` as vertex indices: unsigned integer scalars, each below `vertexCount`.
    std::vector<double> readIndices(int index, size_t vertexCount, const std::string& from) const;

  private:
    [[noreturn]] void fail(const std::string& message, const std::string& ptr) const;
    /// The bytes of buffer view `view`, checked to lie inside its buffer; `from` is the pointer
    /// of the reference, for a view that does not exist.
    const unsigned char* viewBytes(int view, const std::string& from, size_t* length,
                                   size_t* stride) const;

    const tinygltf::Model& model_;
    std::string file_;
};

}  // namespace glint::gltf
