# Parameter reading shared by every node: one reader, one exit code for a bad parameter.
add_library(bayes_imitation_ros_params ${CMAKE_CURRENT_LIST_DIR}/node_params.cc)
target_include_directories(bayes_imitation_ros_params PUBLIC
  ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(bayes_imitation_ros_params PUBLIC ${catkin_LIBRARIES})
install(TARGETS bayes_imitation_ros_params
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
