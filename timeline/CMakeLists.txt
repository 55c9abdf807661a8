# The animation core (paper section 7.2): keyframes, tweening, LOD merging, fisheye time warp and
# smoothness metrics over the editing engine. No Qt.
file(GLOB timeline_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tfs_timeline STATIC ${timeline_sources})
add_library(tfs::timeline ALIAS tfs_timeline)
target_include_directories(tfs_timeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tfs_timeline PUBLIC tfs_engine PRIVATE nlohmann_json::nlohmann_json)
