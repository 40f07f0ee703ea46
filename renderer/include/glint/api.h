// SPDX-License-Identifier: Apache-2.0
// What libglint exports. The core library is built with hidden visibility, so only the SDK —
// declarations marked GLINT_API in these headers — is visible to plugins: the engine's internals
// (plugin host, scene builder, Embree layer) cannot be linked against, and plugins cannot come to
// depend on them. Polymorphic SDK classes are marked as a whole, so their vtables and type_info
// have one identity across the core and every plugin (dynamic_cast and exceptions across
// libraries need it, even for classes whose members are all inline).
#pragma once

#define GLINT_API __attribute__((visibility("default")))
