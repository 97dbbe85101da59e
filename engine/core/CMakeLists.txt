target_sources(augmap_engine PRIVATE
    pose2d.h
    sensor_types.h)
