add_executable(cell_node ${CMAKE_CURRENT_LIST_DIR}/cell_node_main.cc)
target_link_libraries(cell_node bayes_imitation_ros_conversion bayes_imitation_ros_params ${catkin_LIBRARIES})
install(TARGETS cell_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
