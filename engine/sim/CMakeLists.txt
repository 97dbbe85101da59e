# The lab simulator: world, sensors, scripted tour, scenario files, ground-truth map.
target_sources(augmap_engine_sim PRIVATE
    sim_random.h
    world.h world.cpp
    lidar.h lidar.cpp
    odometry_sim.h odometry_sim.cpp
    tour.h tour.cpp
    scenario.h scenario.cpp
    simulator.h simulator.cpp
    ground_truth.h ground_truth.cpp)
target_link_libraries(augmap_engine_sim PRIVATE ${OpenCV_LIBS})
target_include_directories(augmap_engine_sim SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
