# SPDX-License-Identifier: Apache-2.0
# glint_add_plugin(NAME SOURCE... [LIBS lib...]) builds one plugin module, glint_NAME.so.
# Used by Glint's own plugins and, through find_package(Glint), by out-of-tree plugins. Plugins
# get Glint's warning flags (Glint::warnings; errors with -DGLINT_WERROR=ON), and are linked with
# --no-undefined: a plugin that uses anything but the SDK libglint exports (and the LIBS it names)
# fails to link, instead of failing to load at run time.
function(glint_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LIBS")
  set(target glint_${name})
  add_library(${target} MODULE ${arg_UNPARSED_ARGUMENTS})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME glint_${name}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PRIVATE Glint::core Glint::warnings ${arg_LIBS})
  if(NOT GLINT_SANITIZE)  # sanitizer runtimes are resolved by the program that loads the plugin
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  if(DEFINED GLINT_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GLINT_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED GLINT_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${GLINT_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
