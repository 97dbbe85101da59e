# Benchmarks: built with the project, never run by the default ctest (see BENCHMARKS.md).
add_executable(bench_rbpf bench_rbpf.cpp)
target_link_libraries(bench_rbpf PRIVATE augmap_engine augmap_warnings ${OpenCV_LIBS})
target_include_directories(bench_rbpf SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(bench_rbpf PRIVATE AUGMAP_SHARED_DATA="${AUGMAP_SHARED_DATA}")
