# libFuzzer harnesses (clang only: configure with CC=clang CXX=clang++ -DTFS_FUZZ=ON). The
# libraries get coverage instrumentation from the root CMakeLists; each harness links the
# fuzzer's main. Seed corpora live in corpus/; `tfs.sh fuzz` runs every harness for a while.
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(tfs_add_fuzzer name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARGN})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

foreach(format nrrd mhd nifti)
    set(extension_nrrd .nrrd)
    set(extension_mhd .mhd)
    set(extension_nifti .nii)
    tfs_add_fuzzer(fuzz_volume_${format} fuzz_volume.cpp tfs_io tfs_render tfs_tf)
    target_compile_definitions(fuzz_volume_${format} PRIVATE
        TFS_FUZZ_EXTENSION="${extension_${format}}")
endforeach()
tfs_add_fuzzer(fuzz_tf_json fuzz_tf_json.cpp tfs_tf)
tfs_add_fuzzer(fuzz_edit_spec fuzz_edit_spec.cpp tfs_edit)
target_compile_definitions(fuzz_edit_spec PRIVATE
    TFS_FUZZ_BASE_DIR="${PROJECT_SOURCE_DIR}/samples/edits")
tfs_add_fuzzer(fuzz_project fuzz_project.cpp tfs_timeline)
target_compile_definitions(fuzz_project PRIVATE
    TFS_FUZZ_BASE_DIR="${PROJECT_SOURCE_DIR}/samples/projects")
