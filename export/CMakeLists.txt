# Presentation videos and image sequences from a tweened animation (FFmpeg's libav* used
# directly, one RAII wrapper per libav object). No Qt. Depends on the timeline (and through it
# the engine).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
file(GLOB export_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tfs_export STATIC ${export_sources})
target_link_libraries(tfs_export PUBLIC tfs_timeline
    PRIVATE PkgConfig::LIBAV nlohmann_json::nlohmann_json)
add_library(tfs::export ALIAS tfs_export)
target_include_directories(tfs_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
