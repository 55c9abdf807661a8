# Finds OpenCV's core, imgproc and imgcodecs from Debian's per-module -dev packages, which ship
# no OpenCVConfig.cmake (that comes with the full libopencv-dev, whose highgui pulls Qt5 in).
# Defines imported targets opencv_core, opencv_imgproc, opencv_imgcodecs.
find_path(TFS_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs)
    find_library(TFS_OPENCV_${module}_LIBRARY opencv_${module} REQUIRED)
    if(NOT TARGET opencv_${module})
        add_library(opencv_${module} UNKNOWN IMPORTED)
        set_target_properties(opencv_${module} PROPERTIES
            IMPORTED_LOCATION ${TFS_OPENCV_${module}_LIBRARY}
            INTERFACE_INCLUDE_DIRECTORIES ${TFS_OPENCV_INCLUDE_DIR})
    endif()
endforeach()
set(OpenCV_INCLUDE_DIRS ${TFS_OPENCV_INCLUDE_DIR})
message(STATUS "OpenCV modules: ${TFS_OPENCV_core_LIBRARY} (+ imgproc, imgcodecs)")
