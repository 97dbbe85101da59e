# libFuzzer targets, one per parser and network-facing decoder (AUGMAP_BUILD_FUZZERS=ON, clang
# only). tests/sanitizers/sanitizers.cmake instruments every library for coverage and with ASan +
# UBSan, so a crash, a leak, undefined behaviour, more than 600 MB or more than 10 s on one input
# all count as findings. The folder can also hold the sanitized test suite (scripts/
# run-sanitizers.sh builds build-asan with AUGMAP_BUILD_TESTS=ON too): ctest -L fuzz runs each
# target for AUGMAP_FUZZ_SECONDS, ctest -LE fuzz the suite; scripts/fuzz-long.sh runs them long.
set(AUGMAP_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

# name, then the longest input worth trying: a little more than the largest seed (libFuzzer grows
# inputs up to it; a longer input only costs time in formats whose limits are tested elsewhere).
set(AUGMAP_FUZZ_TARGETS
    carmen 4096  map_yaml 4096  grid_json 4096  session 4096  journal 4096
    edit_script 8192  scenario 8192  rosbridge_json 8192  rosbridge_cbor 4096)
set(AUGMAP_FUZZ_TARGET_NAMES "")
set(_out "")
list(LENGTH AUGMAP_FUZZ_TARGETS n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET AUGMAP_FUZZ_TARGETS ${i} name)
    list(GET AUGMAP_FUZZ_TARGETS ${j} max_len)
    list(APPEND AUGMAP_FUZZ_TARGET_NAMES ${name})
    string(APPEND _out "${name} ${max_len}\n")
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_support.h fuzz_rosbridge.h)
    target_link_libraries(fuzz_${name} PRIVATE augmap_engine augmap_warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # Seeds: the small files kept here, plus (scenario, edit script) the project's own.
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name STREQUAL "scenario")
        set(seeds ${PROJECT_SOURCE_DIR}/resources/scenarios)
    elseif(name STREQUAL "edit_script")
        set(seeds ${PROJECT_SOURCE_DIR}/resources/scenarios/edits)
    endif()
    # New inputs go to a corpus folder in the build tree (the first folder); seeds are only read.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    set(crashes ${CMAKE_CURRENT_BINARY_DIR}/crashes/${name})
    file(MAKE_DIRECTORY ${corpus} ${crashes})
    add_test(NAME fuzz_${name}
        COMMAND fuzz_${name} -max_total_time=${AUGMAP_FUZZ_SECONDS} -rss_limit_mb=600
                -timeout=10 -max_len=${max_len} -print_final_stats=1
                -artifact_prefix=${crashes}/
                -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict ${corpus} ${seeds})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz
        TIMEOUT 600
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
# For scripts/fuzz-long.sh: the targets and their max_len, one "name max_len" a line.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${_out}")
list(TRANSFORM AUGMAP_FUZZ_TARGET_NAMES PREPEND fuzz_)
add_custom_target(fuzzers DEPENDS ${AUGMAP_FUZZ_TARGET_NAMES})
