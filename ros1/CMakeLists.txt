# The native ROS 1 link. Two targets, because the generated ROS 1 message headers build only as
# C++17 (GCC 12) and the engine's headers only as C++20:
#   augmap_ros1_node  C++17, roscpp + tf2; its interface ros1_node.h has plain types only.
#   augmap_ros1       C++20, the engine side: LiveSource feeding, MapLink, session setup.
add_library(augmap_ros1_node STATIC ros1_node.h ros1_node.cpp)
set_target_properties(augmap_ros1_node PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF)
target_include_directories(augmap_ros1_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(augmap_ros1_node PRIVATE PkgConfig::AUGMAP_ROS1 Threads::Threads augmap_warnings)

add_library(augmap_ros1 STATIC ros1_link.h ros1_link.cpp)
target_compile_features(augmap_ros1 PUBLIC cxx_std_20)
target_link_libraries(augmap_ros1 PUBLIC augmap_engine augmap_ros1_node PRIVATE augmap_warnings)
