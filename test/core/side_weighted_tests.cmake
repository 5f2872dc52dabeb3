# The side-weighted feature model (docs/side_weighted_model.md).
catkin_add_gtest(side_weighted_feature_model_test ${CMAKE_CURRENT_LIST_DIR}/side_weighted_feature_model_test.cpp)
target_link_libraries(side_weighted_feature_model_test bayes_imitation_core gtest_main)
