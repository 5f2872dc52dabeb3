# Message conversions shared by every node: LaserScan <-> Scan, Twist <-> mm/s, deg/s,
# odometry pose -> Odometry + tf, the URG's and the P3-DX's readings -> their messages.
add_library(bayes_imitation_ros_conversion ${CMAKE_CURRENT_LIST_DIR}/msg_conversion.cc)
target_include_directories(bayes_imitation_ros_conversion PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS}
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(bayes_imitation_ros_conversion PUBLIC bayes_imitation_core
  bayes_imitation_arcos bayes_imitation_urg ${catkin_LIBRARIES})
add_dependencies(bayes_imitation_ros_conversion ${catkin_EXPORTED_TARGETS}
  ${${PROJECT_NAME}_EXPORTED_TARGETS})
install(TARGETS bayes_imitation_ros_conversion
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
