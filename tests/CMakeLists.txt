# All tests are Qt Test / Qt Quick Test executables registered with CTest, run offscreen.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)

# Real logs live beside the project in ../shared/data; tests that need them skip when absent.
set(AUGMAP_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared CARMEN logs (tests skip when it does not exist)")

add_library(augmap_test_support INTERFACE)
target_include_directories(augmap_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(augmap_test_support INTERFACE
    AUGMAP_SHARED_DATA="${AUGMAP_SHARED_DATA}"
    AUGMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(AUGMAP_TEST_ENV "QT_QPA_PLATFORM=offscreen")
# Each test keeps its crash journal in a folder of its own in the build tree, never in the
# user's app data folder (and never shared between tests running in parallel).
set(AUGMAP_TEST_STATE_ROOT "${CMAKE_BINARY_DIR}/test-state")

# augmap_add_test(<name> LABEL <label> SOURCES <files...> [LIBS <targets...>] [TIMEOUT <s>])
function(augmap_add_test name)
    cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE augmap_warnings augmap_test_support Qt6::Test ${T_LIBS})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    add_test(NAME ${name} COMMAND ${name})
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 120)
    endif()
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABEL}" TIMEOUT ${T_TIMEOUT}
        ENVIRONMENT "${AUGMAP_TEST_ENV};AUGMAP_STATE_DIR=${AUGMAP_TEST_STATE_ROOT}/${name}")
endfunction()

# Sanitized builds (tests/sanitizers/sanitizers.cmake) run several times slower: every TIMEOUT of
# the tests of the calling directory is multiplied by AUGMAP_TEST_TIMEOUT_FACTOR (1 otherwise).
# Each tests/ folder calls it at its end.
function(augmap_scale_timeouts)
    if(AUGMAP_TEST_TIMEOUT_FACTOR GREATER 1)
        get_property(tests DIRECTORY PROPERTY TESTS)
        foreach(t IN LISTS tests)
            get_test_property(${t} TIMEOUT s)
            if(s)
                math(EXPR s "${s} * ${AUGMAP_TEST_TIMEOUT_FACTOR}")
                set_tests_properties(${t} PROPERTIES TIMEOUT ${s})
            endif()
        endforeach()
    endif()
endfunction()

add_subdirectory(engine)
add_subdirectory(cli)
if(AUGMAP_BUILD_APP)
    add_subdirectory(rosbridge)
endif()
if(AUGMAP_BUILD_APP)
    add_subdirectory(app)
    add_subdirectory(qml)
    add_subdirectory(memcheck)
    add_subdirectory(packaging)
endif()
add_subdirectory(bench)
add_subdirectory(ros1)
add_subdirectory(layering)
