# Message conversions shared by every node: LaserScan <-> Scan, Twist <-> mm/s, deg/s,
# odometry pose -> Odometry + tf.
add_library(bayes_imitation_ros_conversion ${CMAKE_CURRENT_LIST_DIR}/msg_conversion.cc)
target_include_directories(bayes_imitation_ros_conversion PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(bayes_imitation_ros_conversion PUBLIC bayes_imitation_core ${catkin_LIBRARIES})
add_dependencies(bayes_imitation_ros_conversion ${catkin_EXPORTED_TARGETS})
install(TARGETS bayes_imitation_ros_conversion
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
