# bayes_imitation_experiments: the paper's experiments over core + simulator
# (scripted operator, teaching protocol with takeover, evaluation). No catkin
# headers or libraries; the teach / evaluate tools are in src/tools.
add_library(bayes_imitation_experiments
  clearance.cc
  evaluation.cc
  localisation_check.cc
  operator_drive.cc
  route.cc
  scripted_operator.cc
  teaching.cc
  trial_monitor.cc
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
