add_rostest_gtest(cell_node_test ${PROJECT_SOURCE_DIR}/test/ros/cell_node.test
  ${PROJECT_SOURCE_DIR}/test/ros/cell_node_test.cpp)
target_include_directories(cell_node_test PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(cell_node_test ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
add_dependencies(cell_node_test cell_node)
