# SPDX-License-Identifier: Apache-2.0
# An example Glint plugin built against an installed Glint, outside Glint's source tree:
#   cmake -S plugins/examples -B build-example -DCMAKE_PREFIX_PATH=/path/to/glint/prefix
#   cmake --build build-example
#   glint render plugins/examples/scene.json -o normals.exr --plugin-path build-example
cmake_minimum_required(VERSION 3.25)
project(GlintExamplePlugins LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Glint 0.1 REQUIRED)

# Builds the modules glint_normals.so (an integrator) and glint_matte.so (a material) in this
# build directory.
glint_add_plugin(normals normals.cpp)
glint_add_plugin(matte matte.cpp)
