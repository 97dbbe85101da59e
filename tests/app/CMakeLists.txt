# Qt Test suites for Augmap.Core (app/), offscreen.
augmap_add_test(tst_edit_layer_model LABEL app SOURCES tst_edit_layer_model.cpp LIBS augmap_core)
augmap_add_test(tst_tile_image LABEL app SOURCES tst_tile_image.cpp LIBS augmap_core)
augmap_add_test(tst_mapper_worker LABEL app SOURCES tst_mapper_worker.cpp LIBS augmap_core TIMEOUT 300)
augmap_add_test(tst_session_controller LABEL app SOURCES tst_session_controller.cpp LIBS augmap_core TIMEOUT 300)
