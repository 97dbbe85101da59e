target_sources(augmap_engine_sources PRIVATE
    sensor_source.h link_status.h
    live_source.h live_source.cpp
    simulator_source.h simulator_source.cpp)
target_sources(augmap_engine_sources PRIVATE
    carmen_log_source.h carmen_log_source.cpp
    no_return_detector.h no_return_detector.cpp)
target_link_libraries(augmap_engine_sources PRIVATE ZLIB::ZLIB Threads::Threads)
