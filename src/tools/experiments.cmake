# bayes_imitation_experiments: the paper's experiments over core + simulator
# (scripted operator, teaching protocol with takeover, evaluation), and the
# headless teach / evaluate tools (no ROS master).
add_library(bayes_imitation_experiments
  ${PROJECT_SOURCE_DIR}/src/experiments/clearance.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/evaluation.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/operator_drive.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/route.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/scripted_operator.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/teaching.cc
  ${PROJECT_SOURCE_DIR}/src/experiments/trial_monitor.cc
)
target_include_directories(bayes_imitation_experiments PUBLIC ${PROJECT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(bayes_imitation_experiments PUBLIC bayes_imitation_sim bayes_imitation_hal
  bayes_imitation_core Threads::Threads)
install(TARGETS bayes_imitation_experiments
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)

foreach(tool teach evaluate)
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/src/tools/${tool}.cc ${PROJECT_SOURCE_DIR}/src/tools/evaluate_world.cc)
  target_link_libraries(${tool} bayes_imitation_experiments bayes_imitation_tool_common)
  target_compile_definitions(${tool} PRIVATE
    BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BAYES_IMITATION_SHARE_DIR="${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}")
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
