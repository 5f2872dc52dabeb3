# The headless teach / evaluate tools over bayes_imitation_experiments
# (src/experiments; no ROS master).
foreach(tool teach evaluate)
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/src/tools/${tool}.cc ${PROJECT_SOURCE_DIR}/src/tools/evaluate_world.cc)
  target_link_libraries(${tool} bayes_imitation_experiments bayes_imitation_tool_common)
  target_compile_definitions(${tool} PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BAYES_IMITATION_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
