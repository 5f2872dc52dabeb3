# The wall-following refinements config_side and place_side (docs/models.md).
catkin_add_gtest(wall_models_test ${CMAKE_CURRENT_LIST_DIR}/wall_models_test.cpp)
target_link_libraries(wall_models_test bayes_imitation_core gtest_main)
# The wall compass under config_side's pose (docs/models.md).
catkin_add_gtest(wall_compass_test ${CMAKE_CURRENT_LIST_DIR}/wall_compass_test.cpp)
target_link_libraries(wall_compass_test bayes_imitation_core gtest_main)
# config_side's re-anchoring after a kidnap (docs/models.md).
catkin_add_gtest(anchored_wall_odometry_test ${CMAKE_CURRENT_LIST_DIR}/anchored_wall_odometry_test.cpp)
target_link_libraries(anchored_wall_odometry_test bayes_imitation_core gtest_main)
