add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(urg)
add_subdirectory(arcos)
add_subdirectory(ros)

# The community's checkers as tests: catkin_lint -W1 (no errors) and
# roslaunch-check on every launch file we ship and every rostest file.
catkin_run_tests_target(lint catkin_lint catkin_lint.xml
  COMMAND "${PROJECT_SOURCE_DIR}/test/lint/catkin_lint_check ${PROJECT_SOURCE_DIR} ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/catkin_lint.xml")
roslaunch_add_file_check(${PROJECT_SOURCE_DIR}/launch)
roslaunch_add_file_check(${PROJECT_SOURCE_DIR}/test/ros)
