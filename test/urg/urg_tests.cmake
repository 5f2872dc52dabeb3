# URG driver tests: codec (pure), clock sync, and session/driver/emulator over
# real pseudo-terminals.
foreach(urg_test scip_codec clock_sync serial_port emulator_control urg_emulator urg_session urg_driver)
  catkin_add_gtest(${urg_test}_test ${PROJECT_SOURCE_DIR}/test/urg/${urg_test}_test.cpp)
  if(TARGET ${urg_test}_test)
    target_link_libraries(${urg_test}_test bayes_imitation_urg_emulator bayes_imitation_urg GTest::gtest_main)
  endif()
endforeach()

# The simulator-world scene of the emulator (needs bayes_imitation_sim and worlds/).
catkin_add_gtest(world_scene_test ${PROJECT_SOURCE_DIR}/test/urg/world_scene_test.cpp)
if(TARGET world_scene_test)
  target_link_libraries(world_scene_test bayes_imitation_urg_world_scene GTest::gtest_main)
  target_compile_definitions(world_scene_test PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The urg_emulator executable itself (arguments, stdin and FIFO commands, clean-up).
catkin_add_gtest(urg_emulator_main_test ${PROJECT_SOURCE_DIR}/test/urg/urg_emulator_main_test.cpp)
if(TARGET urg_emulator_main_test)
  target_link_libraries(urg_emulator_main_test GTest::gtest_main)
  target_compile_definitions(urg_emulator_main_test PRIVATE
    URG_EMULATOR_PATH="$<TARGET_FILE:urg_emulator>")
  add_dependencies(urg_emulator_main_test urg_emulator)
endif()
