cmake_minimum_required(VERSION 3.22)
project(augmap VERSION 0.1.0
        DESCRIPTION "Real-time human-in-the-loop augmented 2D mapping"
        LANGUAGES CXX)

option(AUGMAP_BUILD_APP "Build the Qt application (augmap, Augmap.Core, Augmap.Ui)" ON)
option(AUGMAP_BUILD_TESTS "Build the test suite" ON)
option(AUGMAP_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

# Warnings are attached per target through this interface library (no global flags).
add_library(augmap_warnings INTERFACE)
target_compile_options(augmap_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual>)

# -DAUGMAP_SANITIZE=..., and AUGMAP_BUILD_FUZZERS's instrumentation: before any target.
include(tests/sanitizers/sanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(Ceres 2.1 REQUIRED)  # the graph mapper's sparse optimiser (engine/slam/graph)

# The native ROS 1 link (ros1/): on when Debian's ROS 1 packages are found.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(AUGMAP_ROS1 QUIET IMPORTED_TARGET
        roscpp sensor_msgs nav_msgs geometry_msgs tf2_ros tf2_msgs)
endif()
option(AUGMAP_WITH_ROS1 "Build the native ROS 1 link (augmap-cli ros, File > Connect to ROS)"
    ${AUGMAP_ROS1_FOUND})
if(AUGMAP_WITH_ROS1 AND NOT AUGMAP_ROS1_FOUND)
    message(FATAL_ERROR "AUGMAP_WITH_ROS1 is ON but pkg-config does not find roscpp sensor_msgs "
        "nav_msgs geometry_msgs tf2_ros tf2_msgs (scripts/install-deps.sh installs them)")
endif()

add_subdirectory(engine)
if(AUGMAP_WITH_ROS1)
    add_subdirectory(ros1)
endif()

if(AUGMAP_BUILD_APP)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Qml Quick QuickControls2 Widgets)
    qt_standard_project_setup()
endif()
add_subdirectory(app)  # augmap-cli always; the Qt parts only with AUGMAP_BUILD_APP
if(AUGMAP_BUILD_APP)
    add_subdirectory(qml)
endif()

if(AUGMAP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(AUGMAP_BUILD_FUZZERS)
    enable_testing()
    add_subdirectory(tests/fuzz)
endif()

add_subdirectory(packaging)
