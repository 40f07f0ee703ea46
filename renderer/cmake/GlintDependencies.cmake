# SPDX-License-Identifier: Apache-2.0
# Finds the image libraries, working around Debian 12's packaging traps
# (see ../shared/notes/embree3-notes.md).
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

# Debian's OpenColorIOConfig.cmake computes a wrong prefix; pkg-config is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenColorIO REQUIRED IMPORTED_TARGET OpenColorIO)
