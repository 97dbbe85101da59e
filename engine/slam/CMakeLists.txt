target_sources(augmap_engine PRIVATE
    mapper.h
    log_odds_mapper.h log_odds_mapper.cpp)
