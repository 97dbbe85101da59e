# augmap-cli driven as a user would: QProcess, exit codes, files written or not written.
augmap_add_test(tst_cli LABEL cli SOURCES tst_cli.cpp LIBS augmap_engine TIMEOUT 300)
target_compile_definitions(tst_cli PRIVATE AUGMAP_CLI="$<TARGET_FILE:augmap-cli>")
add_dependencies(tst_cli augmap-cli)

# Headless runs with edit scripts: one ctest per lab scenario (a data row each) and one for
# edits surviving the building's growth.
add_executable(tst_edit_runs tst_edit_runs.cpp)
target_link_libraries(tst_edit_runs PRIVATE
    augmap_warnings augmap_test_support Qt6::Test nlohmann_json::nlohmann_json)
set_target_properties(tst_edit_runs PROPERTIES AUTOMOC ON)
target_compile_definitions(tst_edit_runs PRIVATE AUGMAP_CLI="$<TARGET_FILE:augmap-cli>")
add_dependencies(tst_edit_runs augmap-cli)
foreach(scenario lab lab-low-high lab-clutter lab-slip lab-glass-skew)
    add_test(NAME tst_edit_run_${scenario} COMMAND tst_edit_runs scriptReachesTarget:${scenario})
    set_tests_properties(tst_edit_run_${scenario} PROPERTIES LABELS cli TIMEOUT 240
        ENVIRONMENT "${AUGMAP_TEST_ENV}")
endforeach()
add_test(NAME tst_edit_run_slip_ghost COMMAND tst_edit_runs slipLeavesGhostWithoutEdits)
set_tests_properties(tst_edit_run_slip_ghost PROPERTIES LABELS cli TIMEOUT 120
    ENVIRONMENT "${AUGMAP_TEST_ENV}")
add_test(NAME tst_edit_run_bad_script COMMAND tst_edit_runs badScriptIsRejected)
set_tests_properties(tst_edit_run_bad_script PROPERTIES LABELS cli TIMEOUT 60
    ENVIRONMENT "${AUGMAP_TEST_ENV}")
add_test(NAME tst_edit_run_growth COMMAND tst_edit_runs editsSurviveGrowth)
set_tests_properties(tst_edit_run_growth PROPERTIES LABELS cli TIMEOUT 240
    ENVIRONMENT "${AUGMAP_TEST_ENV}")
augmap_scale_timeouts()
