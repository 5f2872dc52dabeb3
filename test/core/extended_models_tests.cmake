# The models beyond the paper's network (docs/models.md) and the policy and
# learner steps they need: back-off, mixture components, step context.
foreach(unit extended_models phase_feature_model policy_extensions)
  catkin_add_gtest(${unit}_test ${CMAKE_CURRENT_LIST_DIR}/${unit}_test.cpp)
  target_link_libraries(${unit}_test bayes_imitation_core gtest_main)
endforeach()
