# Every node and the teleop script answer --help without a ROS master.
catkin_add_gtest(node_help_test ${PROJECT_SOURCE_DIR}/test/ros/node_help_test.cpp)
target_compile_definitions(node_help_test PRIVATE
  CELL_NODE_PATH="$<TARGET_FILE:cell_node>"
  SIM_NODE_PATH="$<TARGET_FILE:sim_node>"
  IMITATION_NODE_PATH="$<TARGET_FILE:imitation_node>"
  URG_DRIVER_NODE_PATH="$<TARGET_FILE:urg_driver_node>"
  P3DX_BASE_NODE_PATH="$<TARGET_FILE:p3dx_base_node>"
  TELEOP_KEYBOARD_PATH="${PROJECT_SOURCE_DIR}/scripts/teleop_keyboard")
target_link_libraries(node_help_test GTest::gtest_main)
add_dependencies(node_help_test cell_node sim_node imitation_node urg_driver_node p3dx_base_node)
