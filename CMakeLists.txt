# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(Glint VERSION 0.1.0 DESCRIPTION "Embree-backed production-style renderer" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/renderer/cmake)

# The build tree mirrors the install tree (bin/, lib/, lib/glint/plugins/, share/glint/) so
# that the core library finds plugins and data the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(GLINT_PLUGIN_SUBDIR ${CMAKE_INSTALL_LIBDIR}/glint/plugins)
set(GLINT_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/glint)

option(GLINT_BUILD_TESTS "Build the test suite" ON)
option(GLINT_BUILD_BENCHMARKS "Build the benchmarks" ON)
include(GlintWarnings)    # Glint::warnings, GLINT_WERROR
include(GlintFuzz)        # GLINT_FUZZ: before GlintSanitize, whose GLINT_SANITIZE it sets
include(GlintSanitize)    # GLINT_SANITIZE: before the targets, which it applies to

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Debian's libtinygltf.so, built against the system stb and nlohmann-json: the glTF importer only
# links it (no TINYGLTF_IMPLEMENTATION here).
find_package(TinyGLTF REQUIRED)
include(GlintDependencies)

add_subdirectory(renderer)
add_subdirectory(plugins)

if(GLINT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
