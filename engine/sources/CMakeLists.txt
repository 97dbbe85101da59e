target_sources(augmap_engine PRIVATE
    sensor_source.h
    simulator_source.h simulator_source.cpp)
