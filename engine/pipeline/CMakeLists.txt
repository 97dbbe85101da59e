target_sources(augmap_engine PRIVATE
    mapping_pipeline.h mapping_pipeline.cpp)
