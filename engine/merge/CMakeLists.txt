target_sources(augmap_engine_merge PRIVATE
    merge_rule.h
    edit_layer.h edit_layer.cpp
    merger.h merger.cpp
    remote_edits.h remote_edits.cpp)
