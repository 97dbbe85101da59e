# libFuzzer targets, one per parser (AUGMAP_BUILD_FUZZERS=ON, clang only; a build folder of its
# own, e.g. CC=clang CXX=clang++ cmake -S . -B build-fuzz -DAUGMAP_BUILD_FUZZERS=ON
# -DAUGMAP_BUILD_APP=OFF -DAUGMAP_BUILD_TESTS=OFF). The engine is instrumented for coverage
# and built with ASan + UBSan, so a crash, a leak, undefined behaviour, more than 600 MB or
# more than 10 s on one input all count as findings. ctest -L fuzz runs each for
# AUGMAP_FUZZ_SECONDS; scripts/fuzz-long.sh runs them long.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AUGMAP_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
endif()
set(AUGMAP_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")

set(AUGMAP_FUZZ_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
foreach(layer IN LISTS AUGMAP_ENGINE_TARGETS)  # every engine folder's library
    target_compile_options(${layer} PRIVATE -fsanitize=fuzzer-no-link ${AUGMAP_FUZZ_SANITIZE})
endforeach()
target_link_options(augmap_engine INTERFACE ${AUGMAP_FUZZ_SANITIZE})

foreach(name carmen map_yaml grid_json session journal edit_script scenario)
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_support.h)
    target_link_libraries(fuzz_${name} PRIVATE augmap_engine augmap_warnings)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${AUGMAP_FUZZ_SANITIZE})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${AUGMAP_FUZZ_SANITIZE})
    # Seeds: the small files kept here, plus (scenario, edit script) the project's own.
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name STREQUAL "scenario")
        set(seeds ${PROJECT_SOURCE_DIR}/resources/scenarios)
    elseif(name STREQUAL "edit_script")
        set(seeds ${PROJECT_SOURCE_DIR}/resources/scenarios/edits)
    endif()
    # New inputs go to a corpus folder in the build tree (the first folder); seeds are only read.
    set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${corpus})
    add_test(NAME fuzz_${name}
        COMMAND fuzz_${name} -max_total_time=${AUGMAP_FUZZ_SECONDS} -rss_limit_mb=600
                -timeout=10 -max_len=65536 -print_final_stats=1
                -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict ${corpus} ${seeds})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz
        TIMEOUT 600
        ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
