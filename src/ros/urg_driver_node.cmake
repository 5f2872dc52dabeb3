# urg_driver_node: thin ROS wrapper of bayes_imitation_urg (scan + /diagnostics).
# diagnostic_msgs is found on its own so the shared catkin variables stay as
# the top level set them (the lead may move it into the top-level component list).
find_package(diagnostic_msgs REQUIRED)
add_library(bayes_imitation_urg_driver_node ${CMAKE_CURRENT_LIST_DIR}/urg_driver_node.cc)
target_include_directories(bayes_imitation_urg_driver_node PUBLIC
  ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS}
  ${diagnostic_msgs_INCLUDE_DIRS})
target_link_libraries(bayes_imitation_urg_driver_node PUBLIC
  bayes_imitation_urg bayes_imitation_ros_conversion bayes_imitation_ros_params ${catkin_LIBRARIES} ${diagnostic_msgs_LIBRARIES})
add_dependencies(bayes_imitation_urg_driver_node ${catkin_EXPORTED_TARGETS})

add_executable(urg_driver_node ${CMAKE_CURRENT_LIST_DIR}/urg_driver_node_main.cc)
target_link_libraries(urg_driver_node bayes_imitation_urg_driver_node)
install(TARGETS bayes_imitation_urg_driver_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS urg_driver_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# rviz config used by launch/urg.launch rviz:=true (resolved with $(find) in devel
# and install space alike).
install(FILES ${PROJECT_SOURCE_DIR}/docs/urg.rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/docs)
