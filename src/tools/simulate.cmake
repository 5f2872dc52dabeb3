# simulate: headless simulator runs (no ROS master) from a model or a script,
# through the tools' common runner (tool_common) and world lookup (evaluate_world).
add_executable(simulate ${PROJECT_SOURCE_DIR}/src/tools/simulate.cc ${PROJECT_SOURCE_DIR}/src/tools/evaluate_world.cc)
target_link_libraries(simulate bayes_imitation_sim bayes_imitation_hal bayes_imitation_tool_common)
target_compile_definitions(simulate PRIVATE
  BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BAYES_IMITATION_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")
install(TARGETS simulate RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
