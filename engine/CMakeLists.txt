# Engine modules, in dependency order. No Qt anywhere here; VTK and GDCM stay private to io.
tfs_add_module(core PUBLIC_DEPS Threads::Threads
    PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs PNG::PNG)
tfs_add_module(text PUBLIC_DEPS tfs_core PRIVATE_DEPS Freetype::Freetype)
tfs_add_module(tf PUBLIC_DEPS tfs_core PRIVATE_DEPS nlohmann_json::nlohmann_json)
tfs_add_module(io PUBLIC_DEPS tfs_core PRIVATE_DEPS ${VTK_LIBRARIES} gdcmMSFF ZLIB::ZLIB)
tfs_add_module(render PUBLIC_DEPS tfs_core tfs_tf tfs_text)
# A batch of LUTs through the ray cache must give each LUT's image to the bit, so no lane may
# fuse a multiply and an add where another does not (GCC contracts by default where FMA exists,
# e.g. under -march=native).
target_compile_options(tfs_render PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
tfs_add_module(similarity PUBLIC_DEPS tfs_core PRIVATE_DEPS opencv_core opencv_imgproc)
tfs_add_module(optimize PUBLIC_DEPS tfs_core)
tfs_add_module(selection PUBLIC_DEPS tfs_core tfs_render tfs_tf PRIVATE_DEPS opencv_core opencv_imgproc)
tfs_add_module(edit PUBLIC_DEPS tfs_core tfs_tf tfs_io tfs_render tfs_similarity tfs_optimize
    PRIVATE_DEPS tfs_text nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
foreach(module core similarity selection edit)
    get_target_property(kind tfs_${module} TYPE)
    if(NOT kind STREQUAL "INTERFACE_LIBRARY")
        target_include_directories(tfs_${module} PRIVATE ${OpenCV_INCLUDE_DIRS})
    endif()
endforeach()

add_library(tfs_engine INTERFACE)
add_library(tfs::engine ALIAS tfs_engine)
target_link_libraries(tfs_engine INTERFACE tfs_core tfs_text tfs_tf tfs_io tfs_render tfs_similarity
    tfs_optimize tfs_selection tfs_edit)
