target_sources(augmap_engine PRIVATE
    mapping_pipeline.h mapping_pipeline.cpp
    source_spec.h source_spec.cpp)
# Where source_spec.cpp looks for scenarios (besides next to the executable).
target_compile_definitions(augmap_engine PRIVATE
    AUGMAP_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios"
    AUGMAP_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/augmap/scenarios")
