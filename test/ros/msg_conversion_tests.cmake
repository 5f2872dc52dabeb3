# ros/msg_conversion (no master needed).
catkin_add_gtest(msg_conversion_test ${PROJECT_SOURCE_DIR}/test/ros/msg_conversion_test.cpp)
target_link_libraries(msg_conversion_test bayes_imitation_ros_conversion GTest::gtest_main)
