# bayes_imitation_core: features, CPT, policy, logs, model files.
# C++17 standard library, Eigen and yaml-cpp only: no catkin include or library.
add_library(bayes_imitation_core
  cell_table.cc
  cell_tracker.cc
  cones_feature_model.cc
  config_feature_model.cc
  conflict.cc
  drive_arbiter.cc
  explain.cc
  feature_model_factory.cc
  learn_from_source.cc
  learner.cc
  memory_feature_model.cc
  mixture_feature_model.cc
  model_file.cc
  paper_feature_model.cc
  phase_feature_model.cc
  policy.cc
  provenance.cc
  robot_params.cc
  runtime/log_recorder.cc
  runtime/run_clock.cc
  runtime/session.cc
  scan_log.cc
  scan_resampling.cc
  side_weighted_feature_model.cc
  velocity_limiter.cc
  welford.cc
)
target_include_directories(bayes_imitation_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_core PUBLIC Eigen3::Eigen yaml-cpp)

install(TARGETS bayes_imitation_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
