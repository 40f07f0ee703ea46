# SPDX-License-Identifier: Apache-2.0
# GLINT_SANITIZE: a comma-separated list of GCC/Clang sanitizers, e.g. "address,undefined"; empty
# (the default) builds without. The CMake preset `sanitize` and `tools/test --sanitize` set it.
#
# The flags go on every target of the directory that includes this module and below (the core
# library, the program, the plugins, the tests), at compile and at link: the plugins are
# dlopened MODULEs, and an uninstrumented one would hide its own bugs. Not exported with the
# package: a plugin built against an installed Glint chooses its own.
#   -fno-omit-frame-pointer       readable stacks in the reports
#   -fno-sanitize-recover=all     a UBSan finding aborts the test, instead of scrolling past
set(GLINT_SANITIZE "" CACHE STRING
    "Sanitizers for every Glint target, e.g. address,undefined (empty: none)")
if(GLINT_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "GLINT_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(glint_sanitize_flags -fsanitize=${GLINT_SANITIZE} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
  add_compile_options(${glint_sanitize_flags})
  add_link_options(${glint_sanitize_flags})
  unset(glint_sanitize_flags)
endif()
