target_sources(augmap_engine PRIVATE
    sensor_source.h link_status.h
    live_source.h live_source.cpp
    simulator_source.h simulator_source.cpp)
target_sources(augmap_engine PRIVATE
    carmen_log_source.h carmen_log_source.cpp
    no_return_detector.h no_return_detector.cpp)
