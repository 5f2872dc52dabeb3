# Learning records from rosbags (scan + odom or cmd_vel), for `learn --bag`.
add_library(bayes_imitation_bag ${CMAKE_CURRENT_LIST_DIR}/bag_record_source.cc)
target_include_directories(bayes_imitation_bag PUBLIC
  ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(bayes_imitation_bag PUBLIC
  bayes_imitation_ros_conversion bayes_imitation_core ${catkin_LIBRARIES})
add_dependencies(bayes_imitation_bag ${catkin_EXPORTED_TARGETS})
install(TARGETS bayes_imitation_bag
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

# `learn --bag`: the learn tool (core_tools.cmake, which sorts after this
# fragment) reads bags through this library; deferred until it is defined.
cmake_language(DEFER CALL target_link_libraries learn bayes_imitation_bag)
