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
        PaneLabel.qml
        ScaleBar.qml
        LayerToggles.qml
        MeasureReadout.qml
        MapViewOverlay.qml
        MapLegend.qml
)
target_link_libraries(augmap_ui PRIVATE augmap_core Qt6::Quick)
