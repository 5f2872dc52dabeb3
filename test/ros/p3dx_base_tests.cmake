# p3dx_base_node: message conversions (plain gtest) and a rostest of the real
# node against an in-process emulated P3-DX.
catkin_add_gtest(p3dx_base_node_test ${PROJECT_SOURCE_DIR}/test/ros/p3dx_base_node_test.cpp)
if(TARGET p3dx_base_node_test)
  target_link_libraries(p3dx_base_node_test bayes_imitation_p3dx_base_node GTest::gtest_main)
endif()

add_rostest_gtest(p3dx_base_rostest ${PROJECT_SOURCE_DIR}/test/ros/p3dx_base.test
  ${PROJECT_SOURCE_DIR}/test/ros/p3dx_base_rostest.cpp)
target_include_directories(p3dx_base_rostest PRIVATE ${catkin_INCLUDE_DIRS}
  ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_INCLUDE_DESTINATION})
target_link_libraries(p3dx_base_rostest bayes_imitation_arcos_emulator ${catkin_LIBRARIES}
  ${GTEST_LIBRARIES})
add_dependencies(p3dx_base_rostest p3dx_base_node ${${PROJECT_NAME}_EXPORTED_TARGETS})

# robot.launch's whole stack against arcos_emulator's two devices in one world.
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/robot_emulated.test DEPENDENCIES arcos_emulator
  p3dx_base_node urg_driver_node imitation_node)
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/robot_emulated_run.test DEPENDENCIES arcos_emulator
  p3dx_base_node urg_driver_node imitation_node)
