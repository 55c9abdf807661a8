include(GoogleTest)

add_library(tfs_test_support STATIC support/test_paths.cpp)
target_include_directories(tfs_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(tfs_test_support PUBLIC tfs_core GTest::gtest)
# So a test binary run by hand (not through CTest) still finds baselines and its scratch folder.
target_compile_definitions(tfs_test_support PRIVATE TFS_DEFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TFS_DEFAULT_BINARY_DIR="${PROJECT_BINARY_DIR}")

# DICOM series written with GDCM (io and CLI tests).
add_library(tfs_test_dicom STATIC support/dicom_series_writer.cpp)
target_link_libraries(tfs_test_dicom PUBLIC tfs_core tfs_test_support PRIVATE tfs_io gdcmMSFF)

tfs_add_test_suite(core tfs_core)
tfs_add_test_suite(text tfs_text)
tfs_add_test_suite(tf tfs_tf)
tfs_add_test_suite(io tfs_io)
if(TARGET tfs_io_tests)
    # The io tests write NIfTI/VTI files through VTK's writers and gzip data through zlib.
    target_link_libraries(tfs_io_tests PRIVATE tfs_tf tfs_test_dicom ${VTK_LIBRARIES} ZLIB::ZLIB)
endif()
tfs_add_test_suite(render tfs_render tfs_tf tfs_io)
tfs_add_test_suite(similarity tfs_similarity)
tfs_add_test_suite(optimize tfs_optimize)
tfs_add_test_suite(edit tfs_edit)
tfs_add_test_suite(selection tfs_selection)
tfs_add_test_suite(timeline tfs_timeline)
tfs_add_test_suite(export tfs_export)

# Our crop box against VTK's cropping region on the sample CT: VTK's mapper needs an X display,
# so the test runs under xvfb-run when there is one (bench/vtk_reference).
find_program(XVFB_RUN xvfb-run)
if(TARGET tfs_vtk_reference AND XVFB_RUN)
    add_executable(tfs_vtk_tests vtk/crop_vs_vtk_test.cpp)
    target_link_libraries(tfs_vtk_tests PRIVATE tfs_vtk_reference tfs_io tfs_render tfs_tf
        tfs_test_support GTest::gtest_main)
    add_test(NAME VtkCrop COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24"
        $<TARGET_FILE:tfs_vtk_tests>)
    set_tests_properties(VtkCrop PROPERTIES ENVIRONMENT
        "TFS_SOURCE_DIR=${PROJECT_SOURCE_DIR}\;TFS_BINARY_DIR=${PROJECT_BINARY_DIR}")
endif()

# The Qt studio's GUI tests (QTest under the offscreen platform).
if(TARGET tfs_studio_gui)
    add_subdirectory(gui)
endif()

# End-to-end tests of the command-line tool (exit codes, messages, outputs).
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
if(cli_tests)
    add_executable(tfs_cli_tests ${cli_tests})
    target_link_libraries(tfs_cli_tests PRIVATE tfs_cli tfs_test_support tfs_test_dicom
        GTest::gtest_main)
    target_compile_definitions(tfs_cli_tests PRIVATE TFS_CLI_PATH="$<TARGET_FILE:tfstudio-cli>")
    add_dependencies(tfs_cli_tests tfstudio-cli)
    gtest_discover_tests(tfs_cli_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
        PROPERTIES ENVIRONMENT "TFS_SOURCE_DIR=${PROJECT_SOURCE_DIR}\;TFS_BINARY_DIR=${PROJECT_BINARY_DIR}")
endif()

# `tfstudio-cli farm` against a real single-node Slurm cluster the test starts and stops itself
# (munged, slurmctld, slurmd in the foreground; tests/farm). Skipped (77) only where the daemons
# cannot start. Serial: its jobs use every core.
add_test(NAME farm.slurm
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_farm_test.sh $<TARGET_FILE:tfstudio-cli>
        ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/farm-scratch)
set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
