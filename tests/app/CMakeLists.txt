# Qt Test suites for Augmap.Core (app/), offscreen.
augmap_add_test(tst_edit_layer_model LABEL app SOURCES tst_edit_layer_model.cpp LIBS augmap_core)
augmap_add_test(tst_tile_image LABEL app SOURCES tst_tile_image.cpp LIBS augmap_core)
augmap_add_test(tst_mapper_worker LABEL app SOURCES tst_mapper_worker.cpp LIBS augmap_core TIMEOUT 300)
augmap_add_test(tst_session_controller LABEL app SOURCES tst_session_controller.cpp LIBS augmap_core TIMEOUT 300)
# The real Main.qml fed with synthetic snapshots (QApplication: the plots are Qt Charts).
augmap_add_test(tst_main_window LABEL app SOURCES tst_main_window.cpp
    LIBS augmap_core augmap_coreplugin augmap_ui augmap_uiplugin Qt6::Widgets Qt6::QuickControls2 TIMEOUT 120)
# The operator's loop closures through the worker (graph mapper) and the mapper kind's persistence.
augmap_add_test(tst_closures LABEL app SOURCES tst_closures.cpp LIBS augmap_core TIMEOUT 400)
augmap_scale_timeouts()
