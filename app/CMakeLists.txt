# app/: the headless tool augmap-cli (engine only, always built) and, with AUGMAP_BUILD_APP,
# Augmap.Core: the app's C++ side (worker thread, session controller, edit layer, tile grid
# item) as a static QML module, and the GUI executable augmap.

# The headless tool: engine only, no Qt.
add_executable(augmap-cli
    cli/cli_main.cpp
    cli/cli_args.h cli/cli_args.cpp
    cli/cli_merge.h cli/cli_merge.cpp
    cli/cli_check.h cli/cli_check.cpp
    cli/cli_run.h cli/cli_run.cpp)
target_link_libraries(augmap-cli PRIVATE augmap_engine augmap_warnings)
target_compile_definitions(augmap-cli PRIVATE AUGMAP_VERSION="${PROJECT_VERSION}")

install(TARGETS augmap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(NOT AUGMAP_BUILD_APP)
    return()
endif()

qt_add_library(augmap_core STATIC)
qt_add_qml_module(augmap_core
    URI Augmap.Core
    VERSION 1.0
    RESOURCE_PREFIX /qt/qml
    OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/qml/Augmap/Core
    SOURCES
        map_snapshot.h
        mapper_worker.h mapper_worker.cpp
        edit_layer_model.h edit_layer_model.cpp
        session_controller.h session_controller.cpp
        tile_image.h tile_image.cpp
        tile_grid_item.h tile_grid_item.cpp
)
target_compile_features(augmap_core PUBLIC cxx_std_20)
target_include_directories(augmap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augmap_core
    PUBLIC augmap_engine Qt6::Core Qt6::Gui Qt6::Qml Qt6::Quick
    PRIVATE augmap_warnings)

# The GUI. Links both static QML modules and their plugins.
qt_add_executable(augmap main.cpp)
target_link_libraries(augmap PRIVATE
    augmap_core augmap_coreplugin augmap_ui augmap_uiplugin
    Qt6::QuickControls2 augmap_warnings)
target_compile_definitions(augmap PRIVATE AUGMAP_VERSION="${PROJECT_VERSION}")

install(TARGETS augmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
