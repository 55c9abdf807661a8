# The Qt6 Widgets studio: a thin layer over engine/, timeline/ and export/ (no algorithms here).
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent Charts)
set(CMAKE_AUTOMOC ON)

file(GLOB gui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
# The export dialog needs the export library; without it the studio builds without export.
if(NOT TARGET tfs_export)
    list(FILTER gui_sources EXCLUDE REGEX "export_dialog")
endif()
add_library(tfs_studio_gui STATIC ${gui_sources})
target_include_directories(tfs_studio_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# File dialogs open in the samples folder until the user has chosen a file elsewhere.
target_compile_definitions(tfs_studio_gui PRIVATE TFS_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
target_link_libraries(tfs_studio_gui PUBLIC tfs_engine tfs_timeline Qt6::Widgets Qt6::Concurrent
    Qt6::Charts)
if(TARGET tfs_export)
    target_link_libraries(tfs_studio_gui PUBLIC tfs_export)
    target_compile_definitions(tfs_studio_gui PUBLIC TFS_STUDIO_HAVE_EXPORT=1)
endif()

add_executable(tfstudio main.cpp)
target_link_libraries(tfstudio PRIVATE tfs_studio_gui)
target_compile_definitions(tfstudio PRIVATE TFS_VERSION="${PROJECT_VERSION}"
    TFS_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")
