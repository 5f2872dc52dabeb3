# ARCOS base tests: codec and odometry (pure, hand-computed packets), and the
# driver against the emulator over real pseudo-terminals.
foreach(arcos_test arcos_codec arcos_params odometry)
  catkin_add_gtest(${arcos_test}_test ${PROJECT_SOURCE_DIR}/test/arcos/${arcos_test}_test.cpp)
  if(TARGET ${arcos_test}_test)
    target_link_libraries(${arcos_test}_test bayes_imitation_arcos GTest::gtest_main)
    target_compile_definitions(${arcos_test}_test PRIVATE
      BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()

foreach(arcos_test arcos_emulator arcos_driver)
  catkin_add_gtest(${arcos_test}_test ${PROJECT_SOURCE_DIR}/test/arcos/${arcos_test}_test.cpp)
  if(TARGET ${arcos_test}_test)
    target_link_libraries(${arcos_test}_test bayes_imitation_arcos_emulator GTest::gtest_main)
    target_compile_definitions(${arcos_test}_test PRIVATE
      BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()

# PolicyLoop on the real-robot path: URG driver + ARCOS driver, both devices emulated.
catkin_add_gtest(policy_loop_robot_test ${PROJECT_SOURCE_DIR}/test/arcos/policy_loop_robot_test.cpp)
if(TARGET policy_loop_robot_test)
  target_link_libraries(policy_loop_robot_test bayes_imitation_arcos_emulator bayes_imitation_urg
    bayes_imitation_hal GTest::gtest_main)
  target_compile_definitions(policy_loop_robot_test PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The arcos_emulator executable itself (arguments, stdin commands, clean-up).
catkin_add_gtest(arcos_emulator_main_test ${PROJECT_SOURCE_DIR}/test/arcos/arcos_emulator_main_test.cpp)
if(TARGET arcos_emulator_main_test)
  target_link_libraries(arcos_emulator_main_test bayes_imitation_arcos_emulator GTest::gtest_main)
  target_compile_definitions(arcos_emulator_main_test PRIVATE
    ARCOS_EMULATOR_PATH="$<TARGET_FILE:arcos_emulator>"
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(arcos_emulator_main_test arcos_emulator)
endif()
