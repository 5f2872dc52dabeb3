# The wall-following refinements config_side and place_side (docs/models.md).
catkin_add_gtest(wall_models_test ${CMAKE_CURRENT_LIST_DIR}/wall_models_test.cpp)
target_link_libraries(wall_models_test bayes_imitation_core gtest_main)
