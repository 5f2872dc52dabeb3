# Two machines, one ROS (docs/two_hosts.md): run.launch as the robot with
# ROS_IP=127.0.0.2 (and its own master), station.launch with ROS_IP=127.0.0.3.
# Its own master port, so it needs no rostest lock; pytest writes the result.
catkin_run_tests_target(ros two_hosts_test two_hosts_test.xml
  COMMAND "${CATKIN_ENV} env BAYES_IMITATION_BIN=${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME} /usr/bin/python3 -m pytest -q -p no:cacheprovider --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/two_hosts_test.xml ${PROJECT_SOURCE_DIR}/test/ros/two_hosts_test.py"
  DEPENDENCIES imitation_node sim_node learn)
