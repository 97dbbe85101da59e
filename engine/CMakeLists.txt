# augmap_engine: plain C++20, no Qt. Each subfolder adds its sources to this one target.
add_library(augmap_engine STATIC)
target_compile_features(augmap_engine PUBLIC cxx_std_20)
set_target_properties(augmap_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(augmap_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augmap_engine
    PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE augmap_warnings ${OpenCV_LIBS} yaml-cpp ZLIB::ZLIB Threads::Threads)
target_include_directories(augmap_engine SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The most cells any map may hold (grid/map_limits.h): raise it for maps beyond 10000 x 10000.
set(AUGMAP_MAX_MAP_CELLS 100000000 CACHE STRING "Largest map augmap accepts or grows to, in cells")
target_compile_definitions(augmap_engine PUBLIC AUGMAP_MAX_MAP_CELLS=${AUGMAP_MAX_MAP_CELLS})

add_subdirectory(core)
add_subdirectory(grid)
add_subdirectory(merge)
add_subdirectory(slam)
add_subdirectory(sources)
add_subdirectory(sim)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(edit)
add_subdirectory(pipeline)
add_subdirectory(rosbridge)
