target_sources(augmap_engine_pipeline PRIVATE
    map_link.h
    mapping_pipeline.h mapping_pipeline.cpp
    source_spec.h source_spec.cpp
    edit_script_player.h edit_script_player.cpp)
# Where source_spec.cpp looks for scenarios (besides next to the executable).
target_compile_definitions(augmap_engine_pipeline PRIVATE
    AUGMAP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios"
    AUGMAP_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/augmap/scenarios")
target_link_libraries(augmap_engine_pipeline PRIVATE Threads::Threads)
