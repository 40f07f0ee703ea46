// SPDX-License-Identifier: Apache-2.0
// A plugin that claims another ABI than the host's, to test that the host refuses it.
// The build sets WRONG_ABI_MAJOR_STEP (added to the host's major version) and either
// WRONG_ABI_MINOR_STEP (added to its minor) or WRONG_ABI_MINOR (the minor itself).
#include <glint/glint.h>

#include <cstdint>

namespace {

constexpr uint16_t kMajor = GLINT_ABI_MAJOR + WRONG_ABI_MAJOR_STEP;
#ifdef WRONG_ABI_MINOR_STEP
constexpr uint16_t kMinor = GLINT_ABI_MINOR + WRONG_ABI_MINOR_STEP;
#else
constexpr uint16_t kMinor = WRONG_ABI_MINOR;
#endif

glint::Object* create(const glint::ParamDict&, const glint::FileLoc&) {
    return nullptr;
}

constexpr glint::ParamSpec kParams[] = {{"unused", glint::ParamType::Int, "0", "unused"}};

}  // namespace

GLINT_PLUGIN_EXPORT const glint::PluginInfo* glint_plugin_entry() {
    static const glint::TypeDescriptor types[] = {{glint::Kind::Shape, "wrong_abi_shape",
                                                   "never registered", 1, sizeof(glint::ParamSpec),
                                                   kParams, create}};
    static const glint::PluginInfo info = {
        sizeof(glint::PluginInfo),     kMajor, kMinor, "wrong_abi", "0.0", 1,
        sizeof(glint::TypeDescriptor), types};
    return &info;
}
