// SPDX-License-Identifier: Apache-2.0
// The plugin ABI. A plugin is a shared library exporting one C entry point,
// `glint_plugin_entry`, that returns a plain PluginInfo describing the types it registers.
// The host checks `abiMajor` (must be equal) and `abiMinor` (must not exceed the host's) before
// it touches anything else, and refuses the plugin otherwise.
#pragma once

#include <glint/camera.h>
#include <glint/error.h>
#include <glint/integrator.h>
#include <glint/light.h>
#include <glint/material.h>
#include <glint/object.h>
#include <glint/output.h>
#include <glint/params.h>
#include <glint/shape.h>
#include <glint/texture.h>
#include <glint/version.h>  // GLINT_VERSION_STRING, generated from project(VERSION) by CMake

#include <cstdint>
#include <iterator>

/// Bumped when a change breaks plugins built against an older SDK (layouts, virtual tables).
#define GLINT_ABI_MAJOR 12
/// Bumped when the SDK grows compatibly; a plugin needing a newer minor is refused.
#define GLINT_ABI_MINOR 0

namespace glint {

using FactoryFn = Object* (*)(const ParamDict& params, const FileLoc& loc);

struct TypeDescriptor {
    Kind kind;
    const char* name;
    /// One line describing the type, shown by `glint plugins` and `glint describe`.
    const char* doc;
    uint32_t paramCount;
    /// sizeof(ParamSpec) as the plugin was compiled: `params` is strided by it.
    uint32_t paramSpecSize;
    const ParamSpec* params;
    /// Builds the object from validated parameters; reports bad values with params.error().
    FactoryFn create;
};

struct PluginInfo {
    /// sizeof(PluginInfo) as the plugin was compiled: lets later hosts read older plugins.
    uint32_t structSize;
    uint16_t abiMajor;
    uint16_t abiMinor;
    const char* name;
    const char* version;
    uint32_t typeCount;
    /// sizeof(TypeDescriptor) as the plugin was compiled: `types` is strided by it, so that a
    /// later minor version may append descriptor fields.
    uint32_t typeDescriptorSize;
    const TypeDescriptor* types;
};

}  // namespace glint

#define GLINT_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

/// The entry point every plugin defines (through GLINT_PLUGIN or GLINT_PLUGIN_MODULE) and the
/// host looks up by name.
GLINT_PLUGIN_EXPORT const glint::PluginInfo* glint_plugin_entry();

/// The descriptor of one type, for the macros below: the parameter count and ParamSpec stride are
/// taken from the schema array itself.
#define GLINT_TYPE_DESCRIPTOR(KIND, NAME, DOC, PARAMS, FACTORY)                                 \
    glint::TypeDescriptor {                                                                     \
        KIND, NAME, DOC, uint32_t(std::size(PARAMS)), sizeof(glint::ParamSpec), PARAMS, FACTORY \
    }

/// Defines the entry point of a plugin module registering the types whose descriptors follow
/// its name (a module built from several sources; see GLINT_TYPE).
#define GLINT_PLUGIN_MODULE(NAME, ...)                                        \
    GLINT_PLUGIN_EXPORT const glint::PluginInfo* glint_plugin_entry() {       \
        static const glint::TypeDescriptor types[] = {__VA_ARGS__};           \
        static const glint::PluginInfo info = {sizeof(glint::PluginInfo),     \
                                               GLINT_ABI_MAJOR,               \
                                               GLINT_ABI_MINOR,               \
                                               NAME,                          \
                                               GLINT_VERSION_STRING,          \
                                               uint32_t(std::size(types)),    \
                                               sizeof(glint::TypeDescriptor), \
                                               types};                        \
        return &info;                                                         \
    }

/// Defines the entry point of a plugin registering one type, the common case:
///   GLINT_PLUGIN(glint::Kind::Shape, "sphere", "Analytic sphere", kParams, Sphere::create)
#define GLINT_PLUGIN(KIND, NAME, DOC, PARAMS, FACTORY) \
    GLINT_PLUGIN_MODULE(NAME, GLINT_TYPE_DESCRIPTOR(KIND, NAME, DOC, PARAMS, FACTORY))

/// For a module of several types, one source each: each type's source defines its descriptor,
///   GLINT_TYPE(kUnionType, glint::Kind::Shape, "union", "CSG union", kParams, create)
/// and one more source of the module declares them and defines the entry point:
///   extern const glint::TypeDescriptor kUnionType, kMergeType;
///   GLINT_PLUGIN_MODULE("csg", kUnionType, kMergeType)
/// The descriptors are visible only inside the module (plugins are built with hidden visibility;
/// glint_add_plugin does that).
#define GLINT_TYPE(ID, KIND, NAME, DOC, PARAMS, FACTORY) \
    extern const glint::TypeDescriptor ID;               \
    const glint::TypeDescriptor ID = GLINT_TYPE_DESCRIPTOR(KIND, NAME, DOC, PARAMS, FACTORY);
