# Sources of engine/edit: operator tools and edit scripts.
target_sources(augmap_engine_edit PRIVATE
    edit_tools.h edit_tools.cpp
    edit_dispatch.h edit_dispatch.cpp
    edit_script.h edit_script.cpp)
