cmake_minimum_required(VERSION 3.25)
# C is needed: Debian's VTK exports an MPI target that probes the C compiler.
project(tfstudio VERSION 0.1.0 LANGUAGES C CXX)

option(TFS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TFS_BUILD_BENCH "Build the benchmarks (needs VTK rendering for the reference mapper)" ON)
option(TFS_BUILD_GUI "Build the Qt6 studio (studio/gui)" ON)
option(TFS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O3 -g -DNDEBUG")

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(TFS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# core/imgproc/imgcodecs only: highgui would pull Qt5 in beside our Qt6.
find_package(TfsOpenCV REQUIRED)
# Components listed one by one: a bare find_package(VTK) drags VTK's Qt5 module in.
find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonExecutionModel IOImage IOXML IOLegacy ImagingCore
    CommonMisc)
# DICOM through GDCM (Debian libgdcm-dev): every transfer syntax it decodes.
find_package(GDCM REQUIRED)

include(cmake/TfsModule.cmake)

add_subdirectory(engine)
add_subdirectory(timeline)
add_subdirectory(export)
add_subdirectory(studio)

if(TFS_BUILD_BENCH)
    add_subdirectory(bench)
endif()

if(TFS_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

message(STATUS "tfstudio ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, tests ${TFS_BUILD_TESTS}, "
               "bench ${TFS_BUILD_BENCH}, sanitizers ${TFS_SANITIZE}")
