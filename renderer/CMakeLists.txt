# SPDX-License-Identifier: Apache-2.0
# libglint (Glint::core): the SDK that plugins link against, and nothing else. It is built with
# hidden visibility and exports only what the SDK headers mark GLINT_API (glint/api.h); the
# tests sdk.exports and the plugins' --no-undefined links hold it to that.
add_library(glint_core SHARED
  core/error.cpp
  core/names.cpp
  core/transform.cpp
  core/shape.cpp
  core/material.cpp
  core/camera_frame.cpp
  core/cache_dir.cpp
  core/data_dir.cpp
  core/param_dict.cpp
  core/atomic_file.cpp
  core/memory.cpp
)
add_library(Glint::core ALIAS glint_core)
set_target_properties(glint_core PROPERTIES OUTPUT_NAME glint VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}
                      EXPORT_NAME core
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# glint/version.h: the version of project(), for the program and for every plugin's PluginInfo.
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/glint/version.h @ONLY)
target_include_directories(glint_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(glint_layout_definitions
  GLINT_PLUGIN_SUBDIR="${GLINT_PLUGIN_SUBDIR}"
  GLINT_DATA_SUBDIR="${GLINT_DATA_SUBDIR}"
  GLINT_LIB_SUBDIR="${CMAKE_INSTALL_LIBDIR}"
  GLINT_BUILD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR}")
target_compile_definitions(glint_core PRIVATE ${glint_layout_definitions})
target_link_libraries(glint_core PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:Glint::warnings>)
target_compile_features(glint_core PUBLIC cxx_std_20)
if(NOT GLINT_SANITIZE)
  # Every symbol libglint uses is resolved at link time (the sanitizers' runtimes are not).
  target_link_options(glint_core PRIVATE -Wl,--no-undefined)
endif()

# The engine: scene import, plugin host, Embree layer, render loop. A static library linked into
# the program, the tests and the benchmarks, never into plugins.
add_library(glint_engine STATIC
  scene/json.cpp
  scene/json_values.cpp
  scene/param_set.cpp
  scene/area_light.cpp
  scene/shape_area_light.cpp
  scene/param_builder.cpp
  scene/scene_builder.cpp
  scene/importer.cpp
  scene/json_importer.cpp
  scene/gltf_load.cpp
  scene/gltf_accessor.cpp
  scene/gltf_objects.cpp
  scene/gltf_textures.cpp
  scene/gltf_importer.cpp
  scene/gltf_primitive.cpp
  scene/gltf_subdiv.cpp
  scene/gltf_tangents.cpp
  scene/pov_importer.cpp
  scene/pov/lexer.cpp
  scene/pov/token_stream.cpp
  scene/pov/declarations.cpp
  scene/pov/expressions.cpp
  scene/pov/functions.cpp
  scene/pov/objects.cpp
  scene/pov/objects_mesh.cpp
  scene/pov/objects_numeric.cpp
  scene/pov/user_functions.cpp
  scene/pov/materials.cpp
  scene/pov/image_map.cpp
  scene/pov/textures.cpp
  scene/pov/scene_items.cpp
  scene/pov/emit.cpp
  scene/pov/emit_textures.cpp
  host/plugin_host.cpp
  host/plugin_cache.cpp
  host/imageio.cpp
  accel/device.cpp
  accel/hit_error.cpp
  accel/subdivision_modes.cpp
  accel/tessellation_rate.cpp
  accel/subdivision_choice.cpp
  accel/user_geometry.cpp
  accel/transmission_filter.cpp
  accel/scene_build.cpp
  accel/embree_scene.cpp
  render/renderer.cpp
  render/film_blocks.cpp
  render/image_memory.cpp
  render/checkpoint.cpp
  render/merge_parts.cpp
  render/progress.cpp
  render/samplers.cpp
  render/stats.cpp
)
target_include_directories(glint_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(glint_engine PRIVATE ${glint_layout_definitions}
  GLINT_BUILD_IMAGEIO_MODULE="${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/glint/glint_imageio.so"
  GLINT_OIIO_SONAME="$<TARGET_SONAME_FILE_NAME:OpenImageIO::OpenImageIO>")
# No OpenImageIO here: the engine reaches it through glint_imageio.so, so that a program that
# reads no image does not load it.
target_link_libraries(glint_engine
  PUBLIC glint_core
  PRIVATE embree TBB::tbb nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF
          ${CMAKE_DL_LIBS}
          Threads::Threads Glint::warnings)

# The engine's OpenImageIO calls (host/imageio.h), opened on first use from lib/glint.
add_library(glint_imageio MODULE imageio/imageio_module.cpp)
set_target_properties(glint_imageio PROPERTIES PREFIX "" OUTPUT_NAME glint_imageio
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/glint
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(glint_imageio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glint_imageio PRIVATE OpenImageIO::OpenImageIO Glint::warnings)
if(NOT GLINT_SANITIZE)  # as for glint_core: the program resolves the sanitizers' runtimes
  target_link_options(glint_imageio PRIVATE -Wl,--no-undefined)
endif()
add_dependencies(glint_engine glint_imageio)
install(TARGETS glint_imageio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glint)

add_executable(glint cli/main.cpp cli/info.cpp cli/render_command.cpp cli/merge.cpp
  cli/signals.cpp cli/state_image.cpp)
target_link_libraries(glint PRIVATE glint_engine TBB::tbb TinyGLTF::TinyGLTF Glint::warnings)
set_target_properties(glint PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS glint_core EXPORT GlintTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS glint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/glint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/glint/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glint)
install(EXPORT GlintTargets NAMESPACE Glint:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Glint)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/GlintConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/GlintConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Glint
  PATH_VARS GLINT_PLUGIN_SUBDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/GlintConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/GlintConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/GlintConfigVersion.cmake
              cmake/GlintPlugin.cmake
              cmake/GlintWarnings.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Glint)
