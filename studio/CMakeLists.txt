# The command-line tool and the Qt6 GUI: thin layers over the libraries.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(tfstudio-cli ${cli_sources})
target_link_libraries(tfstudio-cli PRIVATE tfs_engine tfs_timeline tfs_export CLI11::CLI11 nlohmann_json::nlohmann_json)

# The Qt6 desktop studio: widgets in a static library (the app and the GUI tests link it).
if(TFS_BUILD_GUI)
    add_subdirectory(gui)
endif()
