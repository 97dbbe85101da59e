# Augmap.Ui: QML files only. Depends on Augmap.Core (app/).
qt_add_library(augmap_ui STATIC)
qt_add_qml_module(augmap_ui
    URI Augmap.Ui
    VERSION 1.0
    RESOURCE_PREFIX /qt/qml
    OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/qml/Augmap/Ui
    IMPORTS Augmap.Core
    QML_FILES
        Main.qml
        MapToolBar.qml
        MapStatusBar.qml
        HealthPanel.qml
        ToolButtonText.qml
        ConnectRosDialog.qml
        ConnectRosbridgeDialog.qml
        ServeRosbridgeDialog.qml
        ConnectionPanel.qml
        AppActions.qml
        AppMenu.qml
        AppMenuItem.qml
        SaveFileDialog.qml
        PlotsWindow.qml
        PaneLabel.qml
        ScaleBar.qml
        LayerToggles.qml
        MeasureReadout.qml
        MapViewOverlay.qml
        MapLegend.qml
    RESOURCES
        icons/add.svg
        icons/closure.svg
        icons/delete.svg
        icons/erase.svg
        icons/keepout.svg
        icons/measure.svg
        icons/line.svg
        icons/open.svg
        icons/pan.svg
        icons/pause.svg
        icons/play.svg
        icons/pose.svg
        icons/rect.svg
        icons/redo.svg
        icons/revert.svg
        icons/save.svg
        icons/undo.svg
        icons/unknown.svg
        icons/zoom-in.svg
        icons/zoom-out.svg
)
target_link_libraries(augmap_ui PRIVATE augmap_core Qt6::Quick)
