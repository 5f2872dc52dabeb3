# urg_driver_node: message conversions (plain gtest) and a rostest of the real
find_package(diagnostic_msgs REQUIRED)
# node against the emulator with every fault injected.
catkin_add_gtest(urg_driver_node_test ${PROJECT_SOURCE_DIR}/test/ros/urg_driver_node_test.cpp)
if(TARGET urg_driver_node_test)
  target_link_libraries(urg_driver_node_test bayes_imitation_urg_driver_node GTest::gtest_main)
endif()

add_rostest_gtest(urg_driver_rostest ${PROJECT_SOURCE_DIR}/test/ros/urg_driver.test
  ${PROJECT_SOURCE_DIR}/test/ros/urg_driver_rostest.cpp)
target_include_directories(urg_driver_rostest PRIVATE ${catkin_INCLUDE_DIRS}
  ${diagnostic_msgs_INCLUDE_DIRS})
target_link_libraries(urg_driver_rostest bayes_imitation_urg_driver_node ${catkin_LIBRARIES}
  ${diagnostic_msgs_LIBRARIES} ${GTEST_LIBRARIES})
add_dependencies(urg_driver_rostest urg_driver_node urg_emulator)
