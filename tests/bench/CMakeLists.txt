# Benchmarks: built with the project, never run by the default ctest (see BENCHMARKS.md).
add_executable(bench_rbpf bench_rbpf.cpp)
target_link_libraries(bench_rbpf PRIVATE augmap_engine augmap_warnings ${OpenCV_LIBS})
target_include_directories(bench_rbpf SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(bench_rbpf PRIVATE AUGMAP_SHARED_DATA="${AUGMAP_SHARED_DATA}")

add_executable(bench_merge bench_merge.cpp)
target_link_libraries(bench_merge PRIVATE augmap_engine augmap_warnings)

if(AUGMAP_BUILD_APP)
    add_executable(bench_tile_grid bench_tile_grid.cpp)
    set_target_properties(bench_tile_grid PROPERTIES AUTOMOC ON)
    target_link_libraries(bench_tile_grid PRIVATE augmap_core augmap_warnings)
endif()

if(AUGMAP_BUILD_APP)
    add_executable(bench_snapshots bench_snapshots.cpp)
    target_link_libraries(bench_snapshots PRIVATE augmap_core augmap_warnings)
endif()

add_executable(bench_graph bench_graph.cpp)
target_link_libraries(bench_graph PRIVATE augmap_engine augmap_warnings)
target_compile_definitions(bench_graph PRIVATE AUGMAP_SHARED_DATA="${AUGMAP_SHARED_DATA}")
if(AUGMAP_BUILD_APP)
    add_executable(bench_rosbridge bench_rosbridge.cpp)
    target_link_libraries(bench_rosbridge PRIVATE augmap_rosbridge Qt6::Core augmap_warnings)
endif()
