# valgrind memcheck of short headless runs: no definite leak, clean worker-thread shutdown.
find_program(VALGRIND valgrind)
if(NOT VALGRIND)
    message(STATUS "valgrind not found: memcheck tests left out")
    return()
endif()
set(MEMCHECK ${VALGRIND} --leak-check=full --show-leak-kinds=definite
    --errors-for-leak-kinds=definite --error-exitcode=3 --num-callers=40
    --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/qt6.4.supp)
add_test(NAME memcheck_app
         COMMAND ${MEMCHECK} $<TARGET_FILE:augmap> --scenario lab --quit-after 6)
add_test(NAME memcheck_worker
         COMMAND ${MEMCHECK} $<TARGET_FILE:tst_mapper_worker> snapshotsCrossThreadsImmutable badSourceReportsFailure)
set_tests_properties(memcheck_app PROPERTIES LABELS memcheck TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;AUGMAP_STATE_DIR=${AUGMAP_TEST_STATE_ROOT}/memcheck_app")
set_tests_properties(memcheck_worker PROPERTIES LABELS memcheck TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;AUGMAP_STATE_DIR=${AUGMAP_TEST_STATE_ROOT}/memcheck_worker")
