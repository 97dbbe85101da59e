# Qt Quick Test: one runner, one ctest per tst_*.qml (each file its own process), offscreen.
find_package(Qt6 6.4 REQUIRED COMPONENTS QuickTest QuickControls2)

add_executable(tst_qml_runner tst_qml_runner.cpp synthetic_map.h)
set_target_properties(tst_qml_runner PROPERTIES AUTOMOC ON)
target_link_libraries(tst_qml_runner PRIVATE
    augmap_core augmap_coreplugin augmap_ui augmap_uiplugin
    Qt6::QuickTest Qt6::QuickControls2 Qt6::Widgets augmap_warnings)

set(AUGMAP_QML_TESTS
    tst_tile_grid.qml
    tst_tools.qml
    tst_send_map.qml
    tst_main_smoke.qml
    tst_map_view.qml
    tst_closures.qml
    tst_rosbridge_dialogs.qml
)
foreach(qml_test IN LISTS AUGMAP_QML_TESTS)
    get_filename_component(name ${qml_test} NAME_WE)
    add_test(NAME qml_${name}
             COMMAND tst_qml_runner -input ${CMAKE_CURRENT_SOURCE_DIR}/${qml_test})
    set_tests_properties(qml_${name} PROPERTIES LABELS qml TIMEOUT 180
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_QUICK_CONTROLS_STYLE=Basic;AUGMAP_STATE_DIR=${AUGMAP_TEST_STATE_ROOT}/qml_${name}")
endforeach()
augmap_scale_timeouts()
