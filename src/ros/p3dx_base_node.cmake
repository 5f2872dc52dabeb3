# p3dx_base_node: thin ROS wrapper of bayes_imitation_arcos (RosAria's topics).
add_library(bayes_imitation_p3dx_base_node ${CMAKE_CURRENT_LIST_DIR}/p3dx_base_node.cc)
target_include_directories(bayes_imitation_p3dx_base_node PUBLIC
  ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS}
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(bayes_imitation_p3dx_base_node PUBLIC
  bayes_imitation_arcos bayes_imitation_ros_conversion bayes_imitation_ros_params ${catkin_LIBRARIES})
add_dependencies(bayes_imitation_p3dx_base_node ${catkin_EXPORTED_TARGETS}
  ${${PROJECT_NAME}_EXPORTED_TARGETS})

add_executable(p3dx_base_node ${CMAKE_CURRENT_LIST_DIR}/p3dx_base_node_main.cc)
target_link_libraries(p3dx_base_node bayes_imitation_p3dx_base_node)
install(TARGETS bayes_imitation_p3dx_base_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS p3dx_base_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
