target_sources(augmap_engine_grid PRIVATE
    grid_info.h grid_info.cpp
    map_limits.h
    dirty_tiles.h dirty_tiles.cpp
    occupancy_grid.h occupancy_grid.cpp
    tiled_grid.h tiled_grid.cpp
    grid_view.h
    line_raster.h line_raster.cpp)
