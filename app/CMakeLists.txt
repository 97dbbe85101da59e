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
if(AUGMAP_WITH_ROS1)
    target_sources(augmap-cli PRIVATE cli/cli_ros.h cli/cli_ros.cpp)
    target_link_libraries(augmap-cli PRIVATE augmap_ros1)
    target_compile_definitions(augmap-cli PRIVATE AUGMAP_WITH_ROS1)
endif()

install(TARGETS augmap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# With Qt: the rosbridge link (app/rosbridge), which augmap-cli serves and connects with.
if(AUGMAP_BUILD_APP)
    add_subdirectory(rosbridge)
    target_sources(augmap-cli PRIVATE cli/cli_rosbridge.h cli/cli_rosbridge.cpp)
    target_link_libraries(augmap-cli PRIVATE augmap_rosbridge)
    target_compile_definitions(augmap-cli PRIVATE AUGMAP_WITH_ROSBRIDGE=1)
endif()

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
        map_snapshot.h map_snapshot_ref.h
        map_camera.h map_camera.cpp
        map_palette.h
        local_path.h
        snapshot_builder.h snapshot_builder.cpp
        mapper_worker.h mapper_worker.cpp
        run_control.h run_control.cpp
        run_status.h run_status.cpp
        crash_journal.h crash_journal.cpp
        map_export.h map_export.cpp
        session_files.h session_files.cpp
        edit_layer_model.h edit_layer_model.cpp
        session_controller.h session_controller.cpp
        tile_image.h tile_image.cpp
        tile_grid_nodes.h tile_grid_nodes.cpp
        tile_grid_item.h tile_grid_item.cpp
        ros_link_status.h ros_link_status.cpp
        rosbridge_service.h rosbridge_service.cpp
)
target_compile_features(augmap_core PUBLIC cxx_std_20)
target_include_directories(augmap_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augmap_core
    PUBLIC augmap_engine augmap_rosbridge Qt6::Core Qt6::Gui Qt6::Qml Qt6::Quick
    PRIVATE augmap_warnings)
if(AUGMAP_WITH_ROS1)  # the ROS 1 source kind and the connection panel's status
    target_link_libraries(augmap_core PUBLIC augmap_ros1)
    target_compile_definitions(augmap_core PUBLIC AUGMAP_WITH_ROS1)
endif()

# The GUI. Links both static QML modules and their plugins.
qt_add_executable(augmap main.cpp)
target_link_libraries(augmap PRIVATE
    augmap_core augmap_coreplugin augmap_ui augmap_uiplugin
    Qt6::QuickControls2 Qt6::Widgets augmap_warnings)
target_compile_definitions(augmap PRIVATE AUGMAP_VERSION="${PROJECT_VERSION}")

install(TARGETS augmap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
