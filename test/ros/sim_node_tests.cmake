# rostest: drives the real sim_node over cmd_vel and checks scan, clock, odom, tf, reset, bump.
add_rostest_gtest(sim_node_test ${PROJECT_SOURCE_DIR}/test/ros/sim_node.test
  ${PROJECT_SOURCE_DIR}/test/ros/sim_node_test.cpp)
target_include_directories(sim_node_test PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_node_test ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
add_dependencies(sim_node_test sim_node)
