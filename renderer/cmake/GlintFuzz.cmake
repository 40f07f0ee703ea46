# SPDX-License-Identifier: Apache-2.0
# GLINT_FUZZ: builds the libFuzzer targets of tests/fuzz (fuzz_json_scene, fuzz_gltf, fuzz_obj,
# fuzz_pov) with -fsanitize=fuzzer,address,undefined; clang only. `tools/fuzz` configures it in build/fuzz.
#
# Every target of the tree (the core library, the dlopened plugins, the tests) is compiled with
# libFuzzer's coverage instrumentation (fuzzer-no-link) and with the sanitizers of
# GLINT_SANITIZE (GlintSanitize.cmake, included after this), which GLINT_FUZZ sets to
# address,undefined when it is empty: the fuzzer then sees and checks the loaders wherever they
# are. Only the fuzz executables link libFuzzer itself; the replay executables
# (tests/fuzz/replay_main.cpp) are built either way.
option(GLINT_FUZZ "Build the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined)" OFF)
if(GLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLINT_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  if(NOT GLINT_SANITIZE)
    set(GLINT_SANITIZE "address,undefined" CACHE STRING
        "Sanitizers for every Glint target, e.g. address,undefined (empty: none)" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
