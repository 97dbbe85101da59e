# engine/io: map_server YAML + image, rosbridge OccupancyGrid JSON, pictures, session files and
# the edit journal. Internal helpers: json_fields.
target_sources(augmap_engine PRIVATE
    io_error.h io_error.cpp
    atomic_file.h atomic_file.cpp
    json_fields.h json_fields.cpp
    grid_json.h grid_json.cpp
    map_yaml.h map_yaml.cpp
    map_picture.h map_picture.cpp
    session.h session.cpp
    edit_journal.h edit_journal.cpp)
