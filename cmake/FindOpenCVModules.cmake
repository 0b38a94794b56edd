# Debian's per-module OpenCV packages (libopencv-core-dev, ...) ship the
# libraries and headers but not OpenCVConfig.cmake, which only comes with the
# heavy libopencv-dev meta package (Qt, VTK). This finds the modules we use
# and defines imported targets OpenCV::<module>; OpenCV_LIBS lists them.
find_path(OpenCVModules_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(OpenCV_LIBS "")
set(_sb_cv_missing "")
foreach(_m IN LISTS OpenCVModules_FIND_COMPONENTS)
  find_library(OpenCVModules_${_m}_LIBRARY NAMES opencv_${_m})
  if(OpenCVModules_${_m}_LIBRARY AND OpenCVModules_INCLUDE_DIR)
    if(NOT TARGET OpenCV::${_m})
      add_library(OpenCV::${_m} SHARED IMPORTED)
      set_target_properties(OpenCV::${_m} PROPERTIES
        IMPORTED_LOCATION "${OpenCVModules_${_m}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCVModules_INCLUDE_DIR}")
    endif()
    list(APPEND OpenCV_LIBS OpenCV::${_m})
  else()
    list(APPEND _sb_cv_missing ${_m})
  endif()
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVModules
  REQUIRED_VARS OpenCVModules_INCLUDE_DIR OpenCV_LIBS
  REASON_FAILURE_MESSAGE "missing OpenCV modules: ${_sb_cv_missing} (apt-get install libopencv-<module>-dev)")
if(_sb_cv_missing)
  set(OpenCVModules_FOUND FALSE)
endif()
