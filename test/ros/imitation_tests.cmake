# imitation_node: rostests of the real node binary (run and learn mode) and a
# plain gtest of the rviz marker builder.
foreach(mode run learn)
  add_rostest_gtest(imitation_${mode}_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_${mode}.test
    ${PROJECT_SOURCE_DIR}/test/ros/imitation_${mode}_test.cpp)
  target_include_directories(imitation_${mode}_test PRIVATE ${PROJECT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
  target_link_libraries(imitation_${mode}_test bayes_imitation_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  target_compile_definitions(imitation_${mode}_test PRIVATE
    IMITATION_NODE_PATH="$<TARGET_FILE:imitation_node>")
  add_dependencies(imitation_${mode}_test imitation_node)
endforeach()

# learn.launch end to end (simulator + robot_state_publisher + imitation_node).
add_rostest_gtest(imitation_launch_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_launch.test
  ${PROJECT_SOURCE_DIR}/test/ros/imitation_launch_test.cpp)
target_include_directories(imitation_launch_test PRIVATE ${PROJECT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(imitation_launch_test bayes_imitation_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
add_dependencies(imitation_launch_test imitation_node sim_node)

catkin_add_gtest(imitation_markers_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_markers_test.cpp)
target_link_libraries(imitation_markers_test bayes_imitation_imitation_node GTest::gtest_main)
catkin_add_gtest(place_markers_test ${PROJECT_SOURCE_DIR}/test/ros/place_markers_test.cpp)
target_link_libraries(place_markers_test bayes_imitation_imitation_node GTest::gtest_main)

# The rosbag reader of `learn --bag` (writes its bags itself, needs no master).
catkin_add_gtest(imitation_bag_record_source_test
  ${PROJECT_SOURCE_DIR}/test/ros/imitation_bag_record_source_test.cpp)
target_link_libraries(imitation_bag_record_source_test bayes_imitation_bag GTest::gtest_main)

# `learn --bag` end to end: the real learn tool on a bag written by the test.
catkin_add_gtest(imitation_learn_bag_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_learn_bag_test.cpp)
target_include_directories(imitation_learn_bag_test PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(imitation_learn_bag_test bayes_imitation_core ${catkin_LIBRARIES} GTest::gtest_main)
target_compile_definitions(imitation_learn_bag_test PRIVATE LEARN_PATH="$<TARGET_FILE:learn>")
add_dependencies(imitation_learn_bag_test learn)

# teleop_keyboard's keys, timeout and exit, through a pseudo-terminal.
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/imitation_teleop.test)

# The scan watchdog on a frozen /clock (use_sim_time, simulator SIGSTOPped).
add_rostest_gtest(imitation_frozen_clock_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_frozen_clock.test
  ${PROJECT_SOURCE_DIR}/test/ros/imitation_frozen_clock_test.cpp)
target_include_directories(imitation_frozen_clock_test PRIVATE ${PROJECT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(imitation_frozen_clock_test bayes_imitation_core ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
target_compile_definitions(imitation_frozen_clock_test PRIVATE
  IMITATION_NODE_PATH="$<TARGET_FILE:imitation_node>" SIM_NODE_PATH="$<TARGET_FILE:sim_node>")
add_dependencies(imitation_frozen_clock_test imitation_node sim_node)

# The place model in run mode (markers against the simulator's truth) and in
# learn mode (learn_on_exit writes its map), with a model taught at test time.
add_rostest_gtest(imitation_place_test ${PROJECT_SOURCE_DIR}/test/ros/imitation_place.test
  ${PROJECT_SOURCE_DIR}/test/ros/imitation_place_test.cpp)
target_include_directories(imitation_place_test PRIVATE ${PROJECT_SOURCE_DIR} ${catkin_INCLUDE_DIRS})
target_link_libraries(imitation_place_test bayes_imitation_core bayes_imitation_ros_conversion ${catkin_LIBRARIES}
  ${GTEST_LIBRARIES})
target_compile_definitions(imitation_place_test PRIVATE IMITATION_NODE_PATH="$<TARGET_FILE:imitation_node>"
  SIM_NODE_PATH="$<TARGET_FILE:sim_node>" TEACH_PATH="$<TARGET_FILE:teach>")
add_dependencies(imitation_place_test imitation_node sim_node teach)
