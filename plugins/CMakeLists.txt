# SPDX-License-Identifier: Apache-2.0
# One line per plugin module; each builds glint_<name>.so into lib/glint/plugins.
include(GlintPlugin)
set(GLINT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${GLINT_PLUGIN_SUBDIR})
set(GLINT_PLUGIN_INSTALL_DIR ${GLINT_PLUGIN_SUBDIR})

# POV-Ray's solid noise (common/noise/povray_noise.h): the pattern texture's and the implicit
# shape's f_noise3d, one implementation linked into both.
add_library(glint_povray_noise STATIC common/noise/povray_noise.cpp)
set_target_properties(glint_povray_noise PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(glint_povray_noise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(glint_povray_noise PUBLIC Glint::core PRIVATE Glint::warnings)

glint_add_plugin(sphere shapes/sphere.cpp)
glint_add_plugin(torus shapes/torus.cpp)
glint_add_plugin(mesh shapes/mesh.cpp)
glint_add_plugin(plane shapes/plane.cpp)
glint_add_plugin(disk shapes/disk.cpp)
glint_add_plugin(polygon shapes/polygon.cpp)
glint_add_plugin(cylinder shapes/cylinder.cpp)
glint_add_plugin(cone shapes/cone.cpp)
glint_add_plugin(box shapes/box.cpp)
glint_add_plugin(implicit shapes/implicit.cpp LIBS glint_povray_noise)
glint_add_plugin(blob shapes/blob.cpp)
glint_add_plugin(bicubic_patch shapes/bicubic_patch.cpp)
glint_add_plugin(subdiv shapes/subdiv.cpp shapes/subdiv/adaptive_mesh.cpp shapes/subdiv/cage_check.cpp shapes/subdiv/limit_intersector.cpp shapes/subdiv/limit_surface.cpp shapes/subdiv/obj_cage.cpp shapes/subdiv/osd_refiner.cpp shapes/subdiv/uniform_refinement.cpp LIBS Glint::OpenSubdiv)
# Types sharing one shape implementation: one module each, one source per type and the module's
# list of them (shapes/modules/).
glint_add_plugin(quadrics shapes/quadric.cpp shapes/ellipsoid.cpp shapes/paraboloid.cpp shapes/hyperboloid.cpp shapes/modules/quadrics.cpp)
glint_add_plugin(csg shapes/union.cpp shapes/intersection.cpp shapes/difference.cpp shapes/merge.cpp shapes/modules/csg.cpp)
# Those types were one module each before: a build tree from then still holds those modules,
# which the host would load besides (or instead of) the new ones.
foreach(retired quadric ellipsoid paraboloid hyperboloid union intersection difference merge)
  file(REMOVE ${GLINT_PLUGIN_OUTPUT_DIR}/glint_${retired}${CMAKE_SHARED_MODULE_SUFFIX})
endforeach()
glint_add_plugin(perspective cameras/perspective.cpp)
glint_add_plugin(screen cameras/screen.cpp)
glint_add_plugin(orthographic cameras/orthographic.cpp)
glint_add_plugin(point lights/point.cpp)
glint_add_plugin(directional lights/directional.cpp)
glint_add_plugin(spot lights/spot.cpp)
glint_add_plugin(environment lights/environment.cpp LIBS OpenImageIO::OpenImageIO)
glint_add_plugin(classic materials/classic.cpp)
glint_add_plugin(emissive materials/emissive.cpp)
glint_add_plugin(diffuse materials/diffuse.cpp)
glint_add_plugin(conductor materials/conductor.cpp)
glint_add_plugin(dielectric materials/dielectric.cpp)
glint_add_plugin(pbr materials/pbr.cpp)
glint_add_plugin(layered materials/layered.cpp)
glint_add_plugin(blend materials/blend.cpp)
glint_add_plugin(whitted integrators/whitted.cpp)
glint_add_plugin(path integrators/path.cpp)
# EXR and PNG through OpenEXR and libpng; JPEG and TIFF through OpenImageIO in a module of their
# own, oiio/glint_oiio_encoder.so, opened on first use (outputs/oiio/image_files.h says why).
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)
glint_add_plugin(oiio outputs/oiio.cpp outputs/oiio/exr_file.cpp outputs/oiio/png_file.cpp outputs/oiio/encoder_loader.cpp LIBS OpenEXR::OpenEXR PNG::PNG PkgConfig::OpenColorIO ${CMAKE_DL_LIBS})
add_library(glint_oiio_encoder MODULE outputs/oiio/encoder_module.cpp)
set_target_properties(glint_oiio_encoder PROPERTIES PREFIX "" OUTPUT_NAME glint_oiio_encoder
                      LIBRARY_OUTPUT_DIRECTORY ${GLINT_PLUGIN_OUTPUT_DIR}/oiio
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(glint_oiio_encoder PRIVATE OpenImageIO::OpenImageIO Glint::warnings)
if(NOT GLINT_SANITIZE)
  target_link_options(glint_oiio_encoder PRIVATE -Wl,--no-undefined)
endif()
add_dependencies(glint_oiio glint_oiio_encoder)
install(TARGETS glint_oiio_encoder LIBRARY DESTINATION ${GLINT_PLUGIN_INSTALL_DIR}/oiio)
glint_add_plugin(constant textures/constant.cpp)
glint_add_plugin(checker textures/checker.cpp)
glint_add_plugin(image textures/image.cpp LIBS OpenImageIO::OpenImageIO)
glint_add_plugin(pattern textures/pattern.cpp textures/pattern/patterns.cpp textures/pattern/colour_map.cpp LIBS glint_povray_noise)

# The OpenColorIO config the oiio output uses unless $OCIO is set: into the build tree's
# share/glint (where the core library looks) and into the install tree's.
configure_file(outputs/ocio/config.ocio ${CMAKE_BINARY_DIR}/${GLINT_DATA_SUBDIR}/ocio/config.ocio COPYONLY)
install(FILES outputs/ocio/config.ocio DESTINATION ${GLINT_DATA_SUBDIR}/ocio)
