target_sources(augmap_engine PRIVATE
    pose2d.h
    sensor_types.h
    process_stats.h process_stats.cpp)
