// SPDX-License-Identifier: Apache-2.0
// Reading a glTF 2.0 file (.gltf or .glb) into tinygltf's model, with the checks tinygltf does not
// make: the GLB container, URIs that leave the model's folder, required extensions Glint cannot
// honour. Every problem is one glint::Error naming the file and, where the problem is in the
// JSON, the JSON pointer of the offending element.
#pragma once

#include <tiny_gltf.h>

#include <functional>
#include <string>
#include <string_view>

namespace glint::gltf {

/// Throws "FILE: error: MESSAGE at POINTER" (pointer: "/accessors/3").
[[noreturn]] void fail(const std::string& file, const std::string& message,
                       const std::string& pointer);

/// The JSON pointer of element `index` of the top-level array `array` ("/nodes/2").
std::string pointer(std::string_view array, size_t index);

/// `v` as messages write numbers: "0.5", "2", "1e+200".
std::string number(double v);

/// Extensions whose content the importer reads; a file may require these.
bool isSupportedExtension(std::string_view name);

/// A URI's %XX escapes decoded (glTF URIs are URI-encoded file names).
std::string urlDecode(const std::string& s);

bool isDataUri(const std::string& uri);

struct LoadOptions {
    /// Reads URIs that are absolute or climb out of the model's folder.
    bool allowExternalFiles = false;
    /// Receives tinygltf's warnings, one line each.
    std::function<void(const std::string&)> warn;
};

/// Loads `path`, as binary glTF when its extension is ".glb". Images hold their file's bytes
/// (Image::image, as_is), undecoded.
tinygltf::Model load(const std::string& path, const LoadOptions& options);

}  // namespace glint::gltf
