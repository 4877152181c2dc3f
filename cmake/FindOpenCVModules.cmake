# Finds the OpenCV modules we install one by one (libopencv-core-dev, ...).
#
# Debian ships OpenCVConfig.cmake and opencv4.pc only in the libopencv-dev
# meta-package, which pulls in Qt, VTK and GDAL (about 1.4 GB); we install the
# module packages alone, so we locate headers and libraries ourselves and
# define imported targets OpenCV::<module>.
#
#   find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs)
#
# Cross builds find the sysroot's OpenCV through CMAKE_FIND_ROOT_PATH
# (cmake/toolchains/); the headers are shared by every architecture, except
# cvconfig.h, which is under include/TRIPLET/opencv4.
include(FindPackageHandleStandardArgs)

find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
find_path(OpenCVModules_ARCH_INCLUDE_DIR opencv2/cvconfig.h
          PATH_SUFFIXES ${CMAKE_LIBRARY_ARCHITECTURE}/opencv4)
mark_as_advanced(OpenCVModules_INCLUDE_DIR OpenCVModules_ARCH_INCLUDE_DIR)
set(_ocv_include_dirs ${OpenCVModules_INCLUDE_DIR})
if(OpenCVModules_ARCH_INCLUDE_DIR)
  list(APPEND _ocv_include_dirs ${OpenCVModules_ARCH_INCLUDE_DIR})
endif()
set(_ocv_required OpenCVModules_INCLUDE_DIR)
foreach(module IN LISTS OpenCVModules_FIND_COMPONENTS)
  find_library(OpenCVModules_${module}_LIBRARY opencv_${module})
  mark_as_advanced(OpenCVModules_${module}_LIBRARY)
  if(OpenCVModules_${module}_LIBRARY)
    set(OpenCVModules_${module}_FOUND TRUE)
  endif()
  list(APPEND _ocv_required OpenCVModules_${module}_LIBRARY)
endforeach()

find_package_handle_standard_args(OpenCVModules REQUIRED_VARS ${_ocv_required} HANDLE_COMPONENTS)

if(OpenCVModules_FOUND)
  foreach(module IN LISTS OpenCVModules_FIND_COMPONENTS)
    if(NOT TARGET OpenCV::${module})
      add_library(OpenCV::${module} UNKNOWN IMPORTED)
      set_target_properties(OpenCV::${module} PROPERTIES
        IMPORTED_LOCATION "${OpenCVModules_${module}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${_ocv_include_dirs}")
    endif()
  endforeach()
endif()
