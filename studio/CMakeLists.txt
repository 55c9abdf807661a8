# The command-line tool and the Qt6 GUI: thin layers over the libraries.
# The commands live in a static library so their pieces (run set-up, farm plans) can be tested
# without going through a process; the executable is main() alone.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(tfs_cli STATIC ${cli_sources})
target_include_directories(tfs_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(tfs_cli PUBLIC tfs_engine tfs_timeline tfs_export CLI11::CLI11
    nlohmann_json::nlohmann_json)
add_executable(tfstudio-cli cli/main.cpp)
target_link_libraries(tfstudio-cli PRIVATE tfs_cli)

# The Qt6 desktop studio: widgets in a static library (the app and the GUI tests link it).
if(TFS_BUILD_GUI)
    add_subdirectory(gui)
endif()
