# Sanitizer and fuzzing instrumentation for a build folder of its own (issue 14), included by the
# top-level CMakeLists before any target so that every augmap library (the engine's folders, the
# Qt core, the CLI) and every test is built with the same flags:
#   -DAUGMAP_SANITIZE=address,undefined   ASan + UBSan (UBSan findings are fatal)
#   -DAUGMAP_SANITIZE=thread              TSan
#   -DAUGMAP_BUILD_FUZZERS=ON             (clang) also libFuzzer's coverage instrumentation, and
#                                         the targets of tests/fuzz; ASan + UBSan unless
#                                         AUGMAP_SANITIZE says otherwise
# One clang folder with both (scripts/run-sanitizers.sh: build-asan) serves the sanitized suite
# and the fuzz targets: the engine is compiled once for both. Objects instrumented for fuzzing
# link into ordinary test executables (the sanitizer runtime has no-op coverage callbacks).
set(AUGMAP_SANITIZE "" CACHE STRING
    "Sanitizers for every target (-fsanitize=...), e.g. address,undefined or thread")
if(AUGMAP_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "AUGMAP_BUILD_FUZZERS needs clang (CC=clang CXX=clang++)")
    endif()
    if(NOT AUGMAP_SANITIZE)
        set(AUGMAP_SANITIZE address,undefined)
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(AUGMAP_SANITIZE)
    add_compile_options(-fsanitize=${AUGMAP_SANITIZE} -fno-omit-frame-pointer)
    add_link_options(-fsanitize=${AUGMAP_SANITIZE})
    if(AUGMAP_SANITIZE MATCHES "undefined")
        add_compile_options(-fno-sanitize-recover=undefined)
    endif()
endif()
# Tests under a sanitizer run 2-10x slower (TSan most): their timeouts scale
# (tests/CMakeLists.txt, augmap_scale_timeouts).
if(AUGMAP_SANITIZE)
    set(AUGMAP_TEST_TIMEOUT_FACTOR 5)
else()
    set(AUGMAP_TEST_TIMEOUT_FACTOR 1)
endif()
