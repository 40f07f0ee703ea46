// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <dlfcn.h>

#include <string>

namespace glint {

/// Directory holding the loaded core library (libglint.so), found with dladdr.
std::string coreLibraryDirectory();

}  // namespace glint
