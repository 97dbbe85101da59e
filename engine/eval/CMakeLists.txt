# Sources of engine/eval are added here.
target_sources(augmap_engine_eval PRIVATE
    trajectory_eval.h trajectory_eval.cpp
    map_accuracy.h map_accuracy.cpp)
target_link_libraries(augmap_engine_eval PRIVATE ${OpenCV_LIBS})
target_include_directories(augmap_engine_eval SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
