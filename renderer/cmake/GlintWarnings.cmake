# SPDX-License-Identifier: Apache-2.0
# Glint::warnings: the one place where Glint's warning flags are chosen. Every target links it:
# the core library, the program, the plugins (through glint_add_plugin, in-tree and out of tree),
# the tests and the benchmarks. Installed with the package, so a plugin built against an
# installed Glint gets the same flags.
#
#   GLINT_WERROR=ON  turns every warning into an error. CI builds with it: .ci/run exports
#                    CI=true, which tools/setup turns into -DGLINT_WERROR=ON (as it does
#                    GLINT_WERROR=ON in the environment), re-configuring a build/ that differs;
#                    the CMake preset `ci` sets it too.
#
# Chosen beyond -Wall -Wextra -Wpedantic (each one has caught a real bug class somewhere):
#   -Wshadow                 a local hiding a member or an outer local
#   -Wnon-virtual-dtor       deleting a plugin object through a base without a virtual destructor
#   -Woverloaded-virtual     an override with a slightly different signature hides, not overrides
#   -Wsuggest-override       the same, for overrides written without `override`
#   -Wcast-align -Wcast-qual a cast that drops alignment or const
#   -Wnull-dereference       paths the optimiser proves dereference null (needs -O1 or more)
#   -Wformat=2               printf-style calls with a non-literal format
#   -Wimplicit-fallthrough   a switch case falling into the next one unannounced
#   -Wmissing-declarations   a function neither declared in a header nor file-local (static or
#                            in an anonymous namespace): an ODR clash waiting between plugins
#   -Wfloat-conversion       an implicit double -> float or floating -> integer narrowing: the
#                            precision loss a renderer must write down when it means it
#   -Wzero-as-null-pointer-constant -Wundef -Wextra-semi -Wredundant-decls -Wmismatched-tags
#                            cheap hygiene, in the SDK headers that every plugin includes too
#   GCC: -Wduplicated-cond -Wduplicated-branches -Wlogical-op  copy-and-paste mistakes
#
# Not chosen, after counting what each reports on the code (GCC 12, Release, unique sites):
#   -Wconversion      beyond -Wfloat-conversion it adds integer -> floating conversions (23
#                     sites, each a loop index or pixel count scaled into a coordinate, none
#                     lossy in range) and integer narrowings; casts there would only add noise.
#   -Wsign-conversion 61 sites, every one an int index or count into a std::vector (size_t) that
#                     is non-negative by construction.
#   -Wdouble-promotion 156 sites: float -> double promotion is how the robust intersectors and
#                     the tests' references buy precision, on purpose.
#   -Wold-style-cast  20 sites, printf's (unsigned long long) casts; Glint writes casts as T(x),
#                     which is the same cast and which the flag accepts, so it would prove nothing.
#   -Wuseless-cast    its 2 sites are casts to int64_t, useless only where int64_t is long.
if(TARGET Glint::warnings)
  return()
endif()

option(GLINT_WERROR "Treat compiler warnings as errors" OFF)

add_library(glint_warnings INTERFACE)
add_library(Glint::warnings ALIAS glint_warnings)
set(glint_warning_flags
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wsuggest-override
  -Wcast-align -Wcast-qual -Wunused -Wnull-dereference -Wformat=2 -Wimplicit-fallthrough
  -Wmissing-declarations -Wfloat-conversion -Wzero-as-null-pointer-constant -Wundef -Wextra-semi
  -Wredundant-decls -Wmismatched-tags)
set(glint_gcc_warning_flags -Wduplicated-cond -Wduplicated-branches -Wlogical-op)
set(glint_gnu_like "$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>")
target_compile_options(glint_warnings INTERFACE
  "$<${glint_gnu_like}:${glint_warning_flags}>"
  "$<$<COMPILE_LANG_AND_ID:CXX,GNU>:${glint_gcc_warning_flags}>")
if(GLINT_WERROR)
  target_compile_options(glint_warnings INTERFACE "$<${glint_gnu_like}:-Werror>")
endif()
unset(glint_warning_flags)
unset(glint_gcc_warning_flags)
unset(glint_gnu_like)
