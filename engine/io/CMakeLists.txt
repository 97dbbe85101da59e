# engine/io: map_server YAML + image, rosbridge OccupancyGrid JSON, pictures, session files and
# the edit journal.
target_sources(augmap_engine_io PRIVATE
    io_error.h io_error.cpp
    atomic_file.h atomic_file.cpp
    grid_fields.h grid_fields.cpp
    grid_json.h grid_json.cpp
    map_yaml.h map_yaml.cpp
    map_picture.h map_picture.cpp
    session.h session.cpp
    edit_journal.h edit_journal.cpp)
target_link_libraries(augmap_engine_io PRIVATE ${OpenCV_LIBS} yaml-cpp ZLIB::ZLIB)
target_include_directories(augmap_engine_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Internal: the grid fields of the JSON readers here and their IoErrors (included as
# "grid_fields.h"; the typed JSON reader itself is core/json_fields.h).
augmap_engine_internal(io grid_fields.h)
