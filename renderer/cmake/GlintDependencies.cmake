# SPDX-License-Identifier: Apache-2.0
# Finds the image libraries, working around two packaging traps of Debian 12 (OpenImageIO 2.4,
# OpenColorIO 2.1), each explained where it is handled.
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO target lists /usr/include/opencv4 even when OpenCV is not installed;
# CMake refuses non-existent include directories, so keep only the ones that exist.
foreach(target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${target})
    get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
    if(dirs)
      set(existing)
      foreach(dir IN LISTS dirs)
        if(EXISTS "${dir}" OR dir MATCHES "\\$<")
          list(APPEND existing "${dir}")
        endif()
      endforeach()
      set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing}")
    endif()
  endif()
endforeach()

# Debian's OpenColorIOConfig.cmake lies in /usr/share/cmake, where find_package does not look, and
# computes a wrong prefix ("/include"); pkg-config is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO)

# Debian's OpenSubdivTargets.cmake names static archives (libosdCPU.a) the package does not ship,
# so find_package(OpenSubdiv) fails: find the header and the shared library, and make the target.
find_path(OpenSubdiv_INCLUDE_DIR opensubdiv/version.h REQUIRED)
find_library(OpenSubdiv_osdCPU_LIBRARY osdCPU REQUIRED)
if(NOT TARGET Glint::OpenSubdiv)
  add_library(Glint::OpenSubdiv UNKNOWN IMPORTED)
  set_target_properties(Glint::OpenSubdiv PROPERTIES
                        IMPORTED_LOCATION "${OpenSubdiv_osdCPU_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${OpenSubdiv_INCLUDE_DIR}")
endif()
