target_sources(augmap_engine_slam PRIVATE
    mapper.h
    log_odds_mapper.h log_odds_mapper.cpp)
target_sources(augmap_engine_slam PRIVATE
    gmapping_params.h gmapping_params.cpp
    shared_tile_map.h shared_tile_map.cpp
    scan_matcher.h scan_matcher.cpp
    particle_weights.h particle_weights.cpp
    thread_pool.h thread_pool.cpp
    rbpf_random.h
    rbpf_mapper.h rbpf_mapper.cpp)
target_sources(augmap_engine_slam PRIVATE
    graph/graph_params.h graph/graph_params.cpp
    graph/likelihood_field.h graph/likelihood_field.cpp
    graph/correlative_matcher.h graph/correlative_matcher.cpp
    graph/pose_graph.h graph/pose_graph.cpp
    graph/graph_map.h graph/graph_map.cpp
    graph/graph_mapper.h graph/graph_mapper.cpp)
target_link_libraries(augmap_engine_slam PRIVATE Ceres::ceres Threads::Threads)
