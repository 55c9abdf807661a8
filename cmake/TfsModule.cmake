# tfs_add_module(NAME DEPS ...): one static library per engine module, built from
# engine/src/NAME/*.cpp with public headers under engine/include/tfs/NAME.
function(tfs_add_module name)
    cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${name}/*.cpp)
    if(NOT sources)  # a module with headers only so far
        add_library(tfs_${name} INTERFACE)
        target_include_directories(tfs_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
        target_link_libraries(tfs_${name} INTERFACE ${ARG_PUBLIC_DEPS})
        return()
    endif()
    add_library(tfs_${name} STATIC ${sources})
    add_library(tfs::${name} ALIAS tfs_${name})
    target_include_directories(tfs_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(tfs_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# tfs_add_test_suite(NAME DEPS ...): one GoogleTest executable from tests/NAME/*_test.cpp.
function(tfs_add_test_suite name)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp)
    if(NOT sources)
        return()
    endif()
    add_executable(tfs_${name}_tests ${sources})
    target_link_libraries(tfs_${name}_tests PRIVATE ${ARGN} tfs_test_support GTest::gtest_main)
    gtest_discover_tests(tfs_${name}_tests
        WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
        PROPERTIES ENVIRONMENT "TFS_SOURCE_DIR=${PROJECT_SOURCE_DIR}\;TFS_BINARY_DIR=${PROJECT_BINARY_DIR}"
        DISCOVERY_TIMEOUT 60)
endfunction()
