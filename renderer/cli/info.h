// SPDX-License-Identifier: Apache-2.0
// `glint info SCENE`: what a scene file imports as, without rendering it.
#pragma once

#include "scene/scene.h"

#include <cstdio>
#include <string>

namespace glint {

class PluginHost;

/// Loads `path` as `glint render` would and prints what it holds: shapes, placements and
/// triangles, materials, textures, lights, camera, integrator and output, render settings, and
/// what the importer did not use (its warnings). For glTF files, the file's own counts too
/// (nodes, meshes, materials, textures, images, cameras, lights, extensions).
void printSceneInfo(const std::string& path, const PluginHost& host,
                    const SceneOverrides& overrides, std::FILE* out);

}  // namespace glint
