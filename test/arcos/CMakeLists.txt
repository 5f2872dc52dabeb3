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
  catkin_add_gtest(${arcos_test}_test ${PROJECT_SOURCE_DIR}/test/arcos/${arcos_test}_test.cpp
    TIMEOUT 240)
  if(TARGET ${arcos_test}_test)
    target_link_libraries(${arcos_test}_test bayes_imitation_arcos_emulator GTest::gtest_main)
    target_compile_definitions(${arcos_test}_test PRIVATE
      BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
