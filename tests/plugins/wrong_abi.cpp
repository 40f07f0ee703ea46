// SPDX-License-Identifier: Apache-2.0
// A plugin that claims another ABI than the host's, to test that the host refuses it.
// WRONG_ABI_MAJOR / WRONG_ABI_MINOR are set by the build.
#include <glint/glint.h>

namespace {

glint::Object* create(const glint::ParamDict&, const glint::FileLoc&) {
    return nullptr;
}

constexpr glint::ParamSpec kParams[] = {{"unused", glint::ParamType::Int, "0", "unused"}};

}  // namespace

GLINT_PLUGIN_EXPORT const glint::PluginInfo* glint_plugin_entry() {
    static const glint::TypeDescriptor types[] = {{glint::Kind::Shape, "wrong_abi_shape",
                                                   "never registered", 1, sizeof(glint::ParamSpec),
                                                   kParams, create}};
    static const glint::PluginInfo info = {sizeof(glint::PluginInfo),
                                           WRONG_ABI_MAJOR,
                                           WRONG_ABI_MINOR,
                                           "wrong_abi",
                                           "0.0",
                                           1,
                                           sizeof(glint::TypeDescriptor),
                                           types};
    return &info;
}
