// SPDX-License-Identifier: Apache-2.0
// The one scene builder every front end drives: the JSON loader today, the glTF and POV-Ray
// importers tomorrow. A front end describes objects (type + ParamSet) in its world space; the
// builder creates them through the plugin host, keeps shape assets and their placements, and
// finish() applies the command line's overrides and the defaults once, whatever the format, then
// maps everything into render space.
#pragma once

#include "host/plugin_host.h"
#include "scene/param_set.h"
#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace glint {

class SceneBuilder {
  public:
    SceneBuilder(const PluginHost& host, std::string sceneFile);

    /// Maps the front end's world to Glint's right-handed one: a left-handed format (POV-Ray)
    /// gives its mirror here, once, instead of converting every value. Identity by default.
    void setGlintFromWorld(const Transform& glintFromWorld);

    /// Scene-wide values ("background", "ambient_light").
    void setSceneParams(const ParamSet& params, const FileLoc& loc);
    /// Render settings (the JSON "render" section's parameters).
    void setRenderParams(const ParamSet& params, const FileLoc& loc);

    void setCamera(ObjectDesc desc) { camera_ = std::move(desc); }
    void setIntegrator(ObjectDesc desc) { integrator_ = std::move(desc); }
    void setOutput(ObjectDesc desc) { output_ = std::move(desc); }
    void addLight(ObjectDesc desc) { lights_.push_back(std::move(desc)); }

    /// Creates a named material; a name defined twice is an error at `nameLoc`.
    void addMaterial(const std::string& name, const FileLoc& nameLoc, const ObjectDesc& desc);
    /// The material named `name`; an error at `loc` listing the defined ones when there is none.
    const Material* material(const std::string& name, const FileLoc& loc) const;
    /// The classic finish's defaults, for shapes that name no material: one shared object.
    const Material* defaultMaterial(const FileLoc& loc);

    /// Creates a shape asset and returns its index. Shapes read from the same file with the same
    /// parameters are one asset (a file names an asset); inline data is an asset of its own.
    size_t addShape(const ObjectDesc& desc);
    /// Places asset `asset` in world space.
    void placeShape(size_t asset, const Transform& worldFromObject, const Material* material,
                    std::string name, const FileLoc& loc);

    /// Applies `overrides` and the defaults (whitted, oiio), creates the camera, lights,
    /// integrator and output, and maps every placement into render space. The builder is spent.
    SceneDescription finish(const SceneOverrides& overrides);

    const std::string& sceneFile() const { return scene_.file; }

  private:
    ParamBuildOptions options(const Transform& renderFromWorld = {}) const;
    ChildShape createChild(const ObjectDesc& desc) const;
    template <typename T>
    std::unique_ptr<T> createAs(Kind kind, const ObjectDesc& desc,
                                const Transform& renderFromWorld = {}) const;

    const PluginHost& host_;
    SceneDescription scene_;
    Transform glintFromWorld_;
    std::optional<ObjectDesc> camera_, integrator_, output_;
    std::vector<ObjectDesc> lights_;
    const Material* defaultMaterial_ = nullptr;
    /// Per asset: where it came from, to recognise the same file named again.
    std::vector<ObjectDesc> assetSources_;
    std::vector<std::vector<Transform>> worldFromObject_;  // per asset, per placement
};

}  // namespace glint
