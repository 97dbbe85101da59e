# Engine unit tests (Qt Test as the runner; the engine itself has no Qt).
augmap_add_test(tst_grid LABEL engine SOURCES tst_grid.cpp LIBS augmap_engine)
augmap_add_test(tst_merge_rule LABEL engine SOURCES tst_merge_rule.cpp LIBS augmap_engine)
augmap_add_test(tst_merger LABEL engine SOURCES tst_merger.cpp LIBS augmap_engine)
augmap_add_test(tst_log_odds_mapper LABEL engine SOURCES tst_log_odds_mapper.cpp LIBS augmap_engine)
augmap_add_test(tst_simulator LABEL engine SOURCES tst_simulator.cpp LIBS augmap_engine)
augmap_add_test(tst_carmen_log_source LABEL engine SOURCES tst_carmen_log_source.cpp LIBS augmap_engine ZLIB::ZLIB)
augmap_add_test(tst_trajectory_eval LABEL engine SOURCES tst_trajectory_eval.cpp LIBS augmap_engine)
