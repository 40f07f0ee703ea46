# SPDX-License-Identifier: Apache-2.0
# Loader fuzz targets (one source per target, LLVMFuzzerTestOneInput), each built twice:
#   fuzz_replay_TARGET  with replay_main.cpp, always: ctest fuzz.replay.TARGET replays
#                       corpus/TARGET/ (seeds and every crash found, kept as regression tests)
#   fuzz_TARGET         with libFuzzer, only with GLINT_FUZZ=ON (clang; see GlintFuzz.cmake
#                       and tools/fuzz)
set(glint_fuzz_targets json_scene gltf obj pov)
get_property(glint_fuzz_plugins DIRECTORY ${PROJECT_SOURCE_DIR}/plugins
             PROPERTY BUILDSYSTEM_TARGETS)

function(glint_fuzz_configure name)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
  target_link_libraries(${name} PRIVATE glint_engine embree TBB::tbb TinyGLTF::TinyGLTF
                        OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json Glint::warnings)
  target_compile_definitions(${name} PRIVATE
    GLINT_FUZZ_PLUGIN_DIR="${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR}")
  # The scenes load plugins from the build tree: build them first.
  add_dependencies(${name} ${glint_fuzz_plugins})
endfunction()

foreach(target IN LISTS glint_fuzz_targets)
  add_executable(fuzz_replay_${target} fuzz_${target}.cpp replay_main.cpp)
  glint_fuzz_configure(fuzz_replay_${target})
  add_test(NAME fuzz.replay.${target}
           COMMAND fuzz_replay_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(GLINT_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    glint_fuzz_configure(fuzz_${target})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
