# augmap-cli driven as a user would: QProcess, exit codes, files written or not written.
augmap_add_test(tst_cli LABEL cli SOURCES tst_cli.cpp LIBS augmap_engine TIMEOUT 300)
target_compile_definitions(tst_cli PRIVATE AUGMAP_CLI="$<TARGET_FILE:augmap-cli>")
add_dependencies(tst_cli augmap-cli)
