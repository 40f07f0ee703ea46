# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
include(GoogleTest)

# Test code builds at -O2, not Release's -O3: a quarter less compile time on the test
# executables (the most of a build on CI's 2 cores; bezier_failure_map_test.cpp 17.1 s -> 12.4 s)
# for code whose speed is not what is measured. The benchmarks (tests/bench) keep -O3.
function(glint_test_optimisation name)
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O2>)
endfunction()

# A GoogleTest executable that runs scenes and plugins in-process (tests/support).
function(glint_add_test_executable name)
  add_executable(${name} support/test_support.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/renderer
                                             ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE glint_engine embree TBB::tbb GTest::gtest_main
                        OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
                        Glint::warnings)
  glint_test_optimisation(${name})
  target_compile_definitions(${name} PRIVATE
    GLINT_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR}"
    GLINT_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    GLINT_TEST_GLINT_EXE="$<TARGET_FILE:glint>"
    GLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
# Tests of header-only code, without plugins or scenes, each in an executable of its own: a
# change to the header (or a mutant of it, tools/mutate) is then checked by rebuilding one source
# file instead of every plugin and test. The source leaves the big unit-test executable.
function(glint_add_header_test name source)
  list(FILTER unit_sources EXCLUDE REGEX "/${source}$")
  set(unit_sources ${unit_sources} PARENT_SCOPE)
  add_executable(${name} unit/${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/renderer/include ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main Glint::warnings)
  glint_test_optimisation(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
# The optics helpers of glint/shading.h.
glint_add_header_test(glint_shading_tests shading_test.cpp)
# The physically based lobes (plugins/materials/common), the SDK's microfacet and Fresnel helpers.
glint_add_header_test(glint_bsdf_tests bsdf_test.cpp ${PROJECT_SOURCE_DIR}/plugins/materials)
# The environment light's 2D distribution (plugins/lights/common).
glint_add_header_test(glint_distribution_tests distribution_test.cpp
                      ${PROJECT_SOURCE_DIR}/plugins/lights)
# The spherical rectangle an emissive polygon samples (plugins/shapes/common).
glint_add_header_test(glint_spherical_rectangle_tests spherical_rectangle_test.cpp
                      ${PROJECT_SOURCE_DIR}/plugins/shapes)
# The path tracer's light BVH (plugins/integrators/common).
glint_add_header_test(glint_light_bvh_tests light_bvh_test.cpp
                      ${PROJECT_SOURCE_DIR}/plugins/integrators)
# The implicit surface's tape, enclosures and root finders (plugins/shapes/implicit).
glint_add_header_test(glint_implicit_tests implicit_tape_test.cpp ${PROJECT_SOURCE_DIR}/plugins/shapes)
target_link_libraries(glint_implicit_tests PRIVATE glint_povray_noise)  # f_noise3d
# The bicubic patch's intersectors and tessellation (plugins/shapes/bezier).
glint_add_header_test(glint_bezier_tests bezier_test.cpp ${PROJECT_SOURCE_DIR}/plugins/shapes
                      ${CMAKE_CURRENT_SOURCE_DIR}/stability)  # the cases the maps share
# The subdiv shape against OpenSubdiv's limit surface: the one test that links OpenSubdiv.
list(FILTER unit_sources EXCLUDE REGEX "/subdiv(_[a-z]+)?_test.cpp$")
# It also builds the plugin's limit surface, adaptive dicing and Newton intersector, which it
# tests directly and evaluates as the reference.
set(subdiv_plugin_dir ${PROJECT_SOURCE_DIR}/plugins/shapes/subdiv)
glint_add_test_executable(glint_subdiv_tests unit/subdiv_test.cpp unit/subdiv_shadow_test.cpp
                          unit/subdiv_uv_test.cpp unit/subdiv_limit_test.cpp
                          unit/subdiv_boundary_test.cpp unit/subdiv_auto_test.cpp
                          ${subdiv_plugin_dir}/limit_surface.cpp
                          ${subdiv_plugin_dir}/limit_intersector.cpp
                          ${subdiv_plugin_dir}/adaptive_mesh.cpp ${subdiv_plugin_dir}/osd_refiner.cpp)
target_include_directories(glint_subdiv_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/shapes)
target_link_libraries(glint_subdiv_tests PRIVATE Glint::OpenSubdiv)
add_dependencies(glint_subdiv_tests glint_subdiv)
gtest_discover_tests(glint_subdiv_tests DISCOVERY_TIMEOUT 60)
glint_add_test_executable(glint_unit_tests ${unit_sources})
# Its code drives the engine and the plugins, which are built -O3 as shipped; at -O1 its 50 files
# build in about 40% less time (most of the test build on CI's 2 cores) and the tests run no
# slower, since their work is done inside the optimised libraries.
target_compile_options(glint_unit_tests PRIVATE $<$<CONFIG:Release>:-O1>)
# implicit_stats_test runs the implicit shape's root finders directly (plugins/shapes/implicit).
target_include_directories(glint_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/shapes)
target_link_libraries(glint_unit_tests PRIVATE glint_povray_noise)
add_dependencies(glint_unit_tests glint)
# Tests load plugins from the build tree: build them first.
get_property(plugin_targets DIRECTORY ${PROJECT_SOURCE_DIR}/plugins PROPERTY BUILDSYSTEM_TARGETS)
add_dependencies(glint_unit_tests ${plugin_targets})
# Plugins that claim a foreign ABI, for the host's refusal tests (not in the plugin directory).
foreach(variant major minor)
  add_library(glint_wrong_${variant} MODULE plugins/wrong_abi.cpp)
  target_link_libraries(glint_wrong_${variant} PRIVATE glint_core Glint::warnings)
  set_target_properties(glint_wrong_${variant} PROPERTIES PREFIX ""
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(glint_unit_tests glint_wrong_${variant})
endforeach()
# The source adds these to the host's ABI version (a definition cannot hold the parentheses
# an expression in a macro needs).
target_compile_definitions(glint_wrong_major PRIVATE WRONG_ABI_MAJOR_STEP=1 WRONG_ABI_MINOR=0)
target_compile_definitions(glint_wrong_minor PRIVATE WRONG_ABI_MAJOR_STEP=0 WRONG_ABI_MINOR_STEP=1)
# A light whose factory never reads one declared parameter, for the host's unused-parameter
# check (not in the plugin directory, so no other test or tool sees it).
add_library(glint_forgetful_light MODULE plugins/forgetful_light.cpp)
target_link_libraries(glint_forgetful_light PRIVATE glint_core Glint::warnings)
set_target_properties(glint_forgetful_light PROPERTIES PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(glint_unit_tests glint_forgetful_light)
gtest_discover_tests(glint_unit_tests DISCOVERY_TIMEOUT 60)

# The stability suite runs as one test so that it prints one table of failure rates.
file(GLOB stability_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
glint_add_test_executable(glint_stability_tests ${stability_sources})
add_dependencies(glint_stability_tests glint ${plugin_targets})
# The implicit surface's and the bicubic patch's failure maps run their numerics directly.
target_include_directories(glint_stability_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/shapes)
target_link_libraries(glint_stability_tests PRIVATE glint_povray_noise)
add_test(NAME stability COMMAND glint_stability_tests)
set_tests_properties(stability PROPERTIES LABELS stability TIMEOUT 600)
add_subdirectory(bench)  # builds only when GLINT_BUILD_BENCHMARKS is ON (checked inside)
add_subdirectory(outoftree)
add_subdirectory(fuzz)  # loader fuzz targets: corpus replays always, libFuzzer with GLINT_FUZZ

# The SDK boundary: libglint exports only what the SDK headers mark GLINT_API, and every plugin
# imports only that (tests/sdk/check_exports.py).
set(plugin_files)
foreach(target IN LISTS plugin_targets)
  get_target_property(target_type ${target} TYPE)
  if(target_type STREQUAL "MODULE_LIBRARY")  # not the static code plugins share
    list(APPEND plugin_files $<TARGET_FILE:${target}>)
  endif()
endforeach()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME sdk.exports
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sdk/check_exports.py
                 $<TARGET_FILE:glint_core> ${PROJECT_SOURCE_DIR}/renderer/include/glint
                 ${plugin_files})
set_tests_properties(sdk.exports PROPERTIES LABELS sdk)

# Tool tests: every plugin's doc block lists exactly the parameters of its schema.
add_test(NAME tools.plugin_docs
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/plugin-docs --check $<TARGET_FILE:glint>)
set_tests_properties(tools.plugin_docs PROPERTIES LABELS tool)

# tools/povcompare against POV-Ray (tests/tools/test_povcompare.py says what each case checks).
# A case skips (exit 77) when POV-Ray, Chromium or the tool's Python environment is missing.
foreach(case pov ref report error_row clean metrics)
  add_test(NAME tools.povcompare.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_povcompare.py
                   ${case} $<TARGET_FILE:glint> ${CMAKE_CURRENT_BINARY_DIR}/povcompare)
  set_tests_properties(tools.povcompare.${case} PROPERTIES LABELS tool SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endforeach()

# tools/glint-farm on a local Dask cluster (tests/tools/test_farm.py says what each case checks).
# glint_exr_equal compares the farm's image with a single render bit for bit. The cases that
# start a cluster skip (exit 77) when Dask cannot be installed from PyPI; they share one lock so
# that two clusters never compete for the cores, nor two cases for the venv's first install.
add_executable(glint_exr_equal tools/exr_equal.cpp)
target_link_libraries(glint_exr_equal PRIVATE OpenImageIO::OpenImageIO Glint::warnings)
foreach(case kill_worker give_up input_error ship bad_input)
  add_test(NAME tools.farm_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_farm.py ${case}
                   $<TARGET_FILE:glint> $<TARGET_FILE:glint_exr_equal>
                   ${CMAKE_CURRENT_BINARY_DIR}/farm)
  set_tests_properties(tools.farm_${case} PROPERTIES LABELS tool SKIP_RETURN_CODE 77
                       TIMEOUT 420 RESOURCE_LOCK glint_farm)
endforeach()
