target_sources(augmap_engine PRIVATE
    grid_info.h grid_info.cpp
    dirty_tiles.h dirty_tiles.cpp
    occupancy_grid.h occupancy_grid.cpp
    line_raster.h line_raster.cpp)
