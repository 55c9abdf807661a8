# GUI tests of the Qt studio: QTest driving real widgets under the offscreen platform.
find_package(Qt6 REQUIRED COMPONENTS Test)
file(GLOB gui_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(test_source ${gui_tests})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(tfs_gui_${test_name} ${test_source})
    target_link_libraries(tfs_gui_${test_name} PRIVATE tfs_studio_gui Qt6::Test)
    set_target_properties(tfs_gui_${test_name} PROPERTIES AUTOMOC ON)
    target_compile_definitions(tfs_gui_${test_name} PRIVATE
        TFS_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME gui.${test_name} COMMAND tfs_gui_${test_name})
    set_tests_properties(gui.${test_name} PROPERTIES TIMEOUT 120 ENVIRONMENT
        "QT_QPA_PLATFORM=offscreen;QT_QPA_FONTDIR=/usr/share/fonts/truetype/dejavu;TFS_SOURCE_DIR=${PROJECT_SOURCE_DIR};TFS_BINARY_DIR=${PROJECT_BINARY_DIR}")
endforeach()

# The user guide's screenshot tour (docs/user-guide.md) must keep working: it drives every view
# on the sample data and fails when a step does.
add_test(NAME gui.screenshot_tour
    COMMAND tfstudio --screenshot ${PROJECT_BINARY_DIR}/gui-screenshots)
set_tests_properties(gui.screenshot_tour PROPERTIES TIMEOUT 300 ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;QT_QPA_FONTDIR=/usr/share/fonts/truetype/dejavu")
