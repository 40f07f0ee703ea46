# SPDX-License-Identifier: Apache-2.0
# Installs Glint into a temporary prefix, builds plugins/examples against it with only
# find_package(Glint) and renders the example scene with the installed glint. Needs the whole
# build (program, core library, plugins) to be up to date: run it after building.
add_test(NAME outoftree.example_plugin
         COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND} GLINT_TEST_CXX=${CMAKE_CXX_COMPILER}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/test_out_of_tree.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(outoftree.example_plugin PROPERTIES LABELS outoftree TIMEOUT 300)
