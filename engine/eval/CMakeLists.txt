# Sources of engine/eval are added here.
target_sources(augmap_engine PRIVATE
    trajectory_eval.h trajectory_eval.cpp
    map_accuracy.h map_accuracy.cpp)
