// SPDX-License-Identifier: Apache-2.0
// Finds, loads and checks plugin modules, and creates scene objects through their factories.
#pragma once

#include "scene/param_builder.h"
#include "scene/param_set.h"

#include <glint/plugin.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glint {

struct RegisteredType {
    const TypeDescriptor* descriptor = nullptr;
    /// The schema in the host's layout of ParamSpec (the plugin's may be of another minor ABI).
    std::vector<ParamSpec> params;
    std::string pluginFile;
    std::string pluginName;
    std::string pluginVersion;
};

class PluginHost {
  public:
    PluginHost() = default;
    PluginHost(const PluginHost&) = delete;
    PluginHost& operator=(const PluginHost&) = delete;

    /// The directories searched, in order: `explicitPaths` (from --plugin-path; files are loaded
    /// directly), $GLINT_PLUGIN_PATH (colon-separated), the install location relative to the
    /// core library (lib/glint/plugins), and the build tree's plugin directory.
    static std::vector<std::string> searchPath(const std::vector<std::string>& explicitPaths);

    /// Loads every glint_*.so on the search path. The first plugin to register a type name wins,
    /// so earlier directories override later ones. Plugins that cannot be loaded or are built
    /// for another ABI are refused; their errors are kept in refused().
    void discover(const std::vector<std::string>& explicitPaths);

    /// Loads one plugin module. Throws glint::Error naming the file when it cannot be opened, has
    /// no entry point, or was built for an incompatible ABI (the message names both versions).
    void load(const std::string& file);

    const std::vector<std::string>& refused() const { return refused_; }
    const std::vector<RegisteredType>& types() const { return types_; }
    const std::vector<std::string>& directories() const { return directories_; }
    /// The type named `name` (of any kind), or nullptr.
    const RegisteredType* find(std::string_view name) const;

    /// Creates an object of plugin type `desc.type`, which must be of `kind`: checks its
    /// parameters against the type's schema, runs the factory and reports parameters it did not
    /// read. Errors about the type point at `desc.typeLoc`, missing parameters at `desc.loc`.
    std::unique_ptr<Object> create(Kind kind, const ObjectDesc& desc,
                                   const ParamBuildOptions& options = {}) const;
    /// The same for a type, parameters and location from any front end.
    std::unique_ptr<Object> create(Kind kind, const std::string& type, const ParamSet& params,
                                   const FileLoc& loc, const ParamBuildOptions& options = {}) const;

  private:
    struct Module;
    std::vector<std::shared_ptr<Module>> modules_;
    std::vector<RegisteredType> types_;
    std::vector<std::string> refused_;
    std::vector<std::string> directories_;
};

}  // namespace glint
