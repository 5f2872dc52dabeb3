# gtests of the simulator library (and of the robot params it reads).
set(_sim_tests
  diff_drive_test
  laser_test
  policy_loop_test
  robot_params_test
  simulator_test
  velocity_script_test
  world_test
)
foreach(_test ${_sim_tests})
  catkin_add_gtest(sim_${_test} ${PROJECT_SOURCE_DIR}/test/sim/${_test}.cpp)
  if(TARGET sim_${_test})
    target_link_libraries(sim_${_test} bayes_imitation_sim bayes_imitation_hal GTest::gtest_main)
    target_compile_definitions(sim_${_test} PRIVATE BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()

# End-to-end test of the simulate tool binary.
catkin_add_gtest(sim_simulate_tool_test ${PROJECT_SOURCE_DIR}/test/sim/simulate_tool_test.cpp)
if(TARGET sim_simulate_tool_test)
  target_link_libraries(sim_simulate_tool_test bayes_imitation_core GTest::gtest_main)
  target_compile_definitions(sim_simulate_tool_test PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SIMULATE_BIN="$<TARGET_FILE:simulate>"
    EVALUATE_BIN="$<TARGET_FILE:evaluate>")
  add_dependencies(sim_simulate_tool_test simulate evaluate)
endif()

# The tools on a localising model's simulated logs (learn, inspect, cells,
# explain, merge, unlearn).
catkin_add_gtest(sim_place_tools_test ${PROJECT_SOURCE_DIR}/test/sim/place_tools_test.cpp)
if(TARGET sim_place_tools_test)
  target_link_libraries(sim_place_tools_test bayes_imitation_core GTest::gtest_main)
  target_compile_definitions(sim_place_tools_test PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SIMULATE_BIN="$<TARGET_FILE:simulate>"
    LEARN_BIN="$<TARGET_FILE:learn>" INSPECT_BIN="$<TARGET_FILE:inspect>" CELLS_BIN="$<TARGET_FILE:cells>"
    EXPLAIN_BIN="$<TARGET_FILE:explain>" MERGE_BIN="$<TARGET_FILE:merge>" UNLEARN_BIN="$<TARGET_FILE:unlearn>")
  add_dependencies(sim_place_tools_test simulate learn inspect cells explain merge unlearn)
endif()
