# Benchmarks (never timed unit tests). See docs/benchmarks.md for the commands and numbers.
# The reference mapper needs VTK's rendering modules, which the engine never links; they are
# listed one by one here because a bare find_package(VTK) drags VTK's Qt5 module in.
find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingVolume
    RenderingVolumeOpenGL2)
# The VTK targets were imported by the root's find_package, and CMake resolves their link
# interfaces there: the X11 and GLEW targets found just now must be visible from that scope.
foreach(dep X11::X11 GLEW::GLEW)
    if(TARGET ${dep})
        set_target_properties(${dep} PROPERTIES IMPORTED_GLOBAL TRUE)
    endif()
endforeach()

add_executable(tfs-bench-render render_bench.cpp vtk_reference.cpp)
target_link_libraries(tfs-bench-render PRIVATE tfs_io tfs_render tfs_tf tfs_core CLI11::CLI11
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
# Registers the OpenGL overrides (render window, ray-cast image display) with VTK's factories.
vtk_module_autoinit(TARGETS tfs-bench-render MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)

# The reference mapper as a library too, for the test that checks the crop box against VTK's
# cropping region (tests/vtk/, run under xvfb-run).
add_library(tfs_vtk_reference STATIC vtk_reference.cpp)
target_include_directories(tfs_vtk_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tfs_vtk_reference PUBLIC tfs_render tfs_tf tfs_core PRIVATE
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2
    VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS tfs_vtk_reference MODULES
    VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)

# Video encoding throughput against the ffmpeg command line (docs/benchmarks.md, Encoding).
add_executable(tfs-bench-encode encode_bench.cpp)
target_link_libraries(tfs-bench-encode PRIVATE tfs_export tfs_io tfs_render tfs_tf tfs_core
    CLI11::CLI11)

# What one energy evaluation costs, per energy (docs/benchmarks.md, Energy).
find_package(benchmark REQUIRED)
add_executable(tfs-bench-energy energy_bench.cpp)
target_link_libraries(tfs-bench-energy PRIVATE tfs_edit tfs_io tfs_render tfs_tf tfs_core
    benchmark::benchmark)

# A clinical-size CT resampled from the sample one (docs/benchmarks.md, Clinical-size volumes).
add_executable(tfs-bench-make-clinical make_clinical.cpp)
target_link_libraries(tfs-bench-make-clinical PRIVATE tfs_io tfs_core CLI11::CLI11)
