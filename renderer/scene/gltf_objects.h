// SPDX-License-Identifier: Apache-2.0
// glTF materials, cameras and punctual lights as Glint object descriptions. glTF's world is
// Glint's: right-handed, +Y up, metres, and a glTF camera looks down its local -Z with +Y up and
// +X to the right of the image, exactly the frame Glint's cameras build from position, look_at
// and up (right = forward x up). So nothing is converted but units and angle conventions.
#pragma once

#include "scene/gltf_accessor.h"
#include "scene/gltf_textures.h"
#include "scene/param_set.h"

#include <tiny_gltf.h>

#include <optional>
#include <string>
#include <vector>

namespace glint::gltf {

/// Material `index` of the model: Glint's `pbr` with glTF's factors and its base colour,
/// metallic-roughness, normal and emissive textures.
ObjectDesc materialDesc(const tinygltf::Model& model, size_t index, const std::string& file,
                        TextureImporter& textures);
/// The material of primitives that name none: glTF's default (white, metallic 1, roughness 1).
ObjectDesc defaultMaterialDesc(const std::string& file);
/// The texture slots a material fills that Glint does not apply (occlusionTexture, the
/// textures of material extensions), for the warning that says so.
std::vector<std::string> unappliedTextureSlots(const tinygltf::Material& material);

/// COLOR_0, read as VEC3 or VEC4, as the mesh shape's `colours` (and `alphas` from VEC4); `ptr`
/// is the attribute's JSON pointer. A component outside 0..1 (an integer accessor that is not
/// normalised, which the spec does not allow) is an error there.
void addVertexColours(const AccessorData& colours, const std::string& file, const std::string& ptr,
                      const FileLoc& loc, ParamSet* params);

struct CameraDesc {
    ObjectDesc desc;
    /// Width over height, when the file gives it: the default resolution follows it.
    std::optional<double> aspect;
};

/// Camera `index` placed by a node whose world transform is `worldFromCamera` (only its origin
/// and axes are used, so scale does not matter); `node` is that node's index, for messages.
CameraDesc cameraDesc(const tinygltf::Model& model, size_t index, const Matrix4& worldFromCamera,
                      size_t node, const std::string& file);

/// KHR_lights_punctual light `index`, placed by node `node` at `worldFromLight`.
ObjectDesc lightDesc(const tinygltf::Model& model, size_t index, const Matrix4& worldFromLight,
                     size_t node, const std::string& file);

/// The vertical field of view Glint's default camera uses, in degrees (the perspective plugin's
/// default).
constexpr double kDefaultFovDegrees = 40;

/// Samples per pixel of a glTF file rendered on its own (the path tracer's noise at 64 spp is
/// a few percent).
constexpr int kDefaultSpp = 64;

/// A perspective camera at `eye` looking at `target`, +Y up.
ObjectDesc lookAtCamera(const Vec3d& eye, const Vec3d& target, double fovDegrees,
                        const std::string& file);

}  // namespace glint::gltf
