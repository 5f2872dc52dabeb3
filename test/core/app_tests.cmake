# Plain C++ units of the ROS application (no ROS): who drives, velocity limits.
catkin_add_gtest(drive_arbiter_test ${CMAKE_CURRENT_LIST_DIR}/drive_arbiter_test.cpp)
target_link_libraries(drive_arbiter_test bayes_imitation_core GTest::gtest_main)
catkin_add_gtest(velocity_limiter_test ${CMAKE_CURRENT_LIST_DIR}/velocity_limiter_test.cpp)
target_link_libraries(velocity_limiter_test bayes_imitation_core GTest::gtest_main)
# The one runtime step: run clock, session (takeover, limits, watchdog, recording).
catkin_add_gtest(session_test ${CMAKE_CURRENT_LIST_DIR}/session_test.cpp)
target_link_libraries(session_test bayes_imitation_core GTest::gtest_main)
