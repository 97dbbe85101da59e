target_sources(augmap_engine_core PRIVATE
    pose2d.h
    sensor_types.h
    input_error.h input_error.cpp
    json_fields.h json_fields.cpp
    process_stats.h process_stats.cpp)
