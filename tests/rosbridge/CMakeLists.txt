# rosbridge: augmap-cli's rosbridge server and client against roslibjs (pinned in package.json /
# package-lock.json, installed by scripts/install-deps.sh into tests/rosbridge/node_modules) and
# raw websocket clients, under Node. One ctest per case; 127.0.0.1, free ports.
find_program(AUGMAP_NODE node)
if(NOT AUGMAP_NODE)
    message(WARNING "node not found: the rosbridge tests are not registered (scripts/install-deps.sh installs it)")
    return()
endif()

set(rosbridge_server_cases latched rosapi edits unsubscribe throttle clients50 stalled malformed oversize
    readme)
foreach(case ${rosbridge_server_cases})
    add_test(NAME tst_rosbridge_${case}
        COMMAND ${AUGMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tst_rosbridge_server.js ${case})
    set_tests_properties(tst_rosbridge_${case} PROPERTIES LABELS rosbridge TIMEOUT 300
        ENVIRONMENT "AUGMAP_CLI=$<TARGET_FILE:augmap-cli>")
endforeach()

set(rosbridge_client_cases relay ros2)
foreach(case ${rosbridge_client_cases})
    add_test(NAME tst_rosbridge_client_${case}
        COMMAND ${AUGMAP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tst_rosbridge_client.js ${case})
    set_tests_properties(tst_rosbridge_client_${case} PROPERTIES LABELS rosbridge TIMEOUT 180
        ENVIRONMENT "AUGMAP_CLI=$<TARGET_FILE:augmap-cli>")
endforeach()

# The app's side (tests/rosbridge/tst_rosbridge_app.cpp): a SessionController serving a session to
# roslibjs, and connected to augmap-cli serving a log and to a robot's rosbridge server.
augmap_add_test(tst_rosbridge_app LABEL rosbridge SOURCES tst_rosbridge_app.cpp LIBS augmap_core
    TIMEOUT 300)
target_compile_definitions(tst_rosbridge_app PRIVATE
    AUGMAP_NODE="${AUGMAP_NODE}"
    AUGMAP_CLI="$<TARGET_FILE:augmap-cli>"
    AUGMAP_ROSBRIDGE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(tst_rosbridge_app augmap-cli)
augmap_scale_timeouts()
