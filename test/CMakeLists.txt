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

# The sweeps' job layer (scripts/sweep_jobs.py, Python, pytest): its unit
# tests, and the Ray back end against the local one (a Ray head on 127.0.0.1;
# Ray from `scripts/setup --with-ray`, which scripts/test runs).
foreach(_sweep_test sweep_jobs_test ray_sweep_test)
  catkin_run_tests_target(sweep ${_sweep_test} ${_sweep_test}.xml
    COMMAND "env BAYES_IMITATION_BIN=${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME} /usr/bin/python3 -m pytest -q -p no:cacheprovider --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/${_sweep_test}.xml ${PROJECT_SOURCE_DIR}/test/sweep/${_sweep_test}.py"
    DEPENDENCIES teach evaluate)
endforeach()
