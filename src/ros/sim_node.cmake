# sim_node: the simulator as a ROS node (scan, odom + tf, bumps, markers, /clock).
add_executable(sim_node
  ${PROJECT_SOURCE_DIR}/src/ros/sim_node_main.cc
  ${PROJECT_SOURCE_DIR}/src/ros/sim_node.cc
  ${PROJECT_SOURCE_DIR}/src/ros/sim_markers.cc
)
target_include_directories(sim_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(sim_node bayes_imitation_sim bayes_imitation_ros_conversion bayes_imitation_ros_params ${catkin_LIBRARIES})
target_compile_definitions(sim_node PRIVATE BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sim_node ${catkin_EXPORTED_TARGETS})
install(TARGETS sim_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
