# gtests of the experiments module (scripted operator, teaching, evaluation).
set(_experiments_tests
  clearance_test
  evaluation_test
  localisation_check_test
  place_localisation_test
  route_test
  scripted_operator_test
  trial_monitor_test
)
foreach(_test ${_experiments_tests})
  catkin_add_gtest(experiments_${_test} ${PROJECT_SOURCE_DIR}/test/experiments/${_test}.cpp)
  if(TARGET experiments_${_test})
    target_link_libraries(experiments_${_test} bayes_imitation_experiments GTest::gtest_main)
    target_compile_definitions(experiments_${_test} PRIVATE BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
