# The wall-following refinements config_side and place_side (docs/models.md).
catkin_add_gtest(wall_models_test ${CMAKE_CURRENT_LIST_DIR}/wall_models_test.cpp)
target_link_libraries(wall_models_test bayes_imitation_core gtest_main)
# The wall compass under config_side's pose (docs/models.md).
catkin_add_gtest(wall_compass_test ${CMAKE_CURRENT_LIST_DIR}/wall_compass_test.cpp)
target_link_libraries(wall_compass_test bayes_imitation_core gtest_main)
