# ROS 1 link end to end with the real middleware on 127.0.0.1: rosmaster on a free port, a bag
# written from a simulated scenario (and from a real log), rosbag play --clock, augmap-cli ros,
# a rospy checker. Label ros.
if(NOT AUGMAP_WITH_ROS1)
    add_test(NAME tst_ros1_link COMMAND ${CMAKE_COMMAND} -E echo
        "SKIPPED: built without ROS 1 (AUGMAP_WITH_ROS1 OFF; scripts/install-deps.sh installs it)")
    set_tests_properties(tst_ros1_link PROPERTIES LABELS ros SKIP_REGULAR_EXPRESSION "SKIPPED")
    return()
endif()

add_executable(ros1_test_helper ros1_test_helper.cpp)
target_link_libraries(ros1_test_helper PRIVATE augmap_engine augmap_warnings augmap_test_support)

set(ROS1_TEST_ARGS
    --cli $<TARGET_FILE:augmap-cli> --helper $<TARGET_FILE:ros1_test_helper>
    --make-bag ${CMAKE_CURRENT_SOURCE_DIR}/make_bag.py)
set(ROS1_TEST_STATE ${CMAKE_BINARY_DIR}/test-state/ros1)
add_test(NAME tst_ros1_link
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros1_link_test.py ${ROS1_TEST_ARGS}
            --state ${ROS1_TEST_STATE}/scenario --scenario lab)
add_test(NAME tst_ros1_link_real_log
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros1_link_test.py ${ROS1_TEST_ARGS}
            --state ${ROS1_TEST_STATE}/real-log
            --log ${AUGMAP_SHARED_DATA}/intel/intel-mrpt-raw.carmen.log.gz --log-seconds 30)
set_tests_properties(tst_ros1_link tst_ros1_link_real_log PROPERTIES LABELS ros TIMEOUT 180
    SKIP_RETURN_CODE 77)
add_dependencies(ros1_test_helper augmap-cli)
# ~mapper: a bad kind refused, the graph mapper mapping a short bag (a few seconds).
add_test(NAME tst_ros1_mapper_param
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros1_mapper_param_test.py
            --cli $<TARGET_FILE:augmap-cli> --helper $<TARGET_FILE:ros1_test_helper>
            --make-bag ${CMAKE_CURRENT_SOURCE_DIR}/make_bag.py
            --state ${ROS1_TEST_STATE}/mapper-param)
set_tests_properties(tst_ros1_mapper_param PROPERTIES LABELS ros TIMEOUT 120)

if(AUGMAP_BUILD_APP)
    augmap_add_test(tst_ros1_app LABEL ros SOURCES tst_ros1_app.cpp LIBS augmap_core TIMEOUT 180)
    target_compile_definitions(tst_ros1_app PRIVATE
        AUGMAP_ROS1_HELPER="$<TARGET_FILE:ros1_test_helper>"
        AUGMAP_ROS1_MAKE_BAG="${CMAKE_CURRENT_SOURCE_DIR}/make_bag.py"
        AUGMAP_ROS1_MAP_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/map_cell_check.py"
        AUGMAP_ROS1_APP_STATE="${CMAKE_BINARY_DIR}/test-state/ros1/app")
    add_dependencies(tst_ros1_app ros1_test_helper)
endif()
augmap_scale_timeouts()
