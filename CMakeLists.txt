cmake_minimum_required(VERSION 3.25)
# C is needed: Debian's VTK exports an MPI target that probes the C compiler.
project(tfstudio VERSION 0.1.0 LANGUAGES C CXX)

option(TFS_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TFS_BUILD_BENCH "Build the benchmarks (needs VTK rendering for the reference mapper)" ON)
option(TFS_BUILD_GUI "Build the Qt6 studio (studio/gui)" ON)
option(TFS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TFS_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; implies coverage instrumentation)" OFF)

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
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 at -O3 reports nlohmann::json's parent links (JSON_DIAGNOSTICS, below) as out of
    # bounds inside std::map (a known false positive of GCC 12 at -O3); clang does not.
    add_compile_options(-Wno-array-bounds)
endif()
if(TFS_SANITIZE)
    # Undefined behaviour stops the run (a report that scrolls by is one nobody reads).
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
if(TFS_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "TFS_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Every nlohmann::json error then carries the JSON pointer of the value it is about, which
# jsonErrorMessage turns into the field path users see. Set for every target: it changes
# basic_json's layout.
add_compile_definitions(JSON_DIAGNOSTICS=1)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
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

if(TFS_FUZZ)
    add_subdirectory(fuzz)
endif()

if(TFS_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

message(STATUS "tfstudio ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, tests ${TFS_BUILD_TESTS}, "
               "bench ${TFS_BUILD_BENCH}, sanitizers ${TFS_SANITIZE}, fuzzers ${TFS_FUZZ}")
