# The packaging test: cpack DEB and TGZ from this build tree, then check and run what they
# install. Label "packaging" (ctest -L packaging runs it alone); part of the default run.
# The script builds augmap, augmap-cli and the icon first (a no-op when up to date), since
# cpack only re-runs the install step.
find_program(AUGMAP_BASH bash REQUIRED)
add_test(NAME packaging
    COMMAND ${AUGMAP_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION}
            ${CMAKE_COMMAND} ${CMAKE_CPACK_COMMAND})
set_tests_properties(packaging PROPERTIES LABELS packaging TIMEOUT 300
    ENVIRONMENT "AUGMAP_STATE_DIR=${AUGMAP_TEST_STATE_ROOT}/packaging")
