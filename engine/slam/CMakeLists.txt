target_sources(augmap_engine PRIVATE
    mapper.h
    log_odds_mapper.h log_odds_mapper.cpp)
target_sources(augmap_engine PRIVATE
    gmapping_params.h gmapping_params.cpp
    shared_tile_map.h shared_tile_map.cpp
    scan_matcher.h scan_matcher.cpp
    particle_weights.h particle_weights.cpp
    thread_pool.h thread_pool.cpp
    rbpf_random.h
    rbpf_mapper.h rbpf_mapper.cpp)
