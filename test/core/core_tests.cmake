# Tests of bayes_imitation_core (no ROS): one gtest per unit.
foreach(unit
    cell_table
    config_place_feature_model
    conflict
    explain
    feature_model_registry
    imitation_runtime
    learn_from_source
    learner
    localisation
    model_file
    paper_feature_model
    policy
    provenance
    registration
    scan_log
    scan_resampling
    trail_feature_model
    welford)
  catkin_add_gtest(${unit}_test ${CMAKE_CURRENT_LIST_DIR}/${unit}_test.cpp)
  target_link_libraries(${unit}_test bayes_imitation_core gtest_main)
endforeach()
# Model files of earlier format versions that must keep loading.
target_compile_definitions(model_file_test PRIVATE
  TEST_MODELS_DIR="${CMAKE_CURRENT_LIST_DIR}/models")

# The core, HAL, sim and URG sources must never include a ROS header.
catkin_add_gtest(no_ros_headers_test ${CMAKE_CURRENT_LIST_DIR}/no_ros_headers_test.cpp)
target_compile_definitions(no_ros_headers_test PRIVATE
  BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(no_ros_headers_test gtest_main)

# The command-line tools, run as the user runs them.
catkin_add_gtest(core_tools_test ${CMAKE_CURRENT_LIST_DIR}/core_tools_test.cpp)
target_link_libraries(core_tools_test bayes_imitation_core gtest_main)
add_dependencies(core_tools_test learn inspect cells merge unlearn explain)
target_compile_definitions(core_tools_test PRIVATE
  LEARN_EXE="$<TARGET_FILE:learn>"
  INSPECT_EXE="$<TARGET_FILE:inspect>"
  CELLS_EXE="$<TARGET_FILE:cells>"
  MERGE_EXE="$<TARGET_FILE:merge>"
  UNLEARN_EXE="$<TARGET_FILE:unlearn>"
  EXPLAIN_EXE="$<TARGET_FILE:explain>")

# Issue 15: outputs, signals, bounds; the tools as a hostile user runs them.
catkin_add_gtest(tool_safety_test ${CMAKE_CURRENT_LIST_DIR}/tool_safety_test.cpp)
target_link_libraries(tool_safety_test bayes_imitation_core gtest_main)
add_dependencies(tool_safety_test learn inspect merge explain)
target_compile_definitions(tool_safety_test PRIVATE
  LEARN_EXE="$<TARGET_FILE:learn>"
  INSPECT_EXE="$<TARGET_FILE:inspect>"
  MERGE_EXE="$<TARGET_FILE:merge>"
  EXPLAIN_EXE="$<TARGET_FILE:explain>")
