// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <glint/api.h>

#include <cstdint>

namespace glint {

/// Kinds of object a plugin can register. Values are stable: they are part of the plugin ABI.
enum class Kind : uint32_t {
    Shape = 0,
    Integrator = 1,
    Output = 2,
    Camera = 3,
    Light = 4,
    Material = 5,
    Texture = 6,
};
/// How many kinds there are: every valid Kind is below it. Kept next to the enum so that a new
/// kind changes both at once; code that walks or checks kinds uses this, not the last kind.
inline constexpr uint32_t kKindCount = uint32_t(Kind::Texture) + 1;

GLINT_API const char* kindName(Kind kind);

/// Base of every object a plugin factory creates. The host owns the object and deletes it
/// through this virtual destructor while the plugin is still loaded.
class GLINT_API Object {
  public:
    virtual ~Object() = default;
};

}  // namespace glint
