# The one parameter reader of every node, and each node's exit code 2 for a bad parameter.
add_rostest_gtest(node_params_test ${PROJECT_SOURCE_DIR}/test/ros/node_params.test
  ${PROJECT_SOURCE_DIR}/test/ros/node_params_test.cpp)
target_include_directories(node_params_test PRIVATE ${PROJECT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(node_params_test bayes_imitation_ros_params ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_compile_definitions(node_params_test PRIVATE
  CELL_NODE_PATH="$<TARGET_FILE:cell_node>"
  SIM_NODE_PATH="$<TARGET_FILE:sim_node>"
  IMITATION_NODE_PATH="$<TARGET_FILE:imitation_node>"
  URG_DRIVER_NODE_PATH="$<TARGET_FILE:urg_driver_node>"
  P3DX_BASE_NODE_PATH="$<TARGET_FILE:p3dx_base_node>")
add_dependencies(node_params_test cell_node sim_node imitation_node urg_driver_node p3dx_base_node)
