# bayes_imitation_core: features, CPT, policy, logs, model files, one folder per
# concern (src/core/X/ beside include/bayes_imitation/core/X/).
# C++17 standard library, Eigen, yaml-cpp, Ceres and nanoflann only (the last two
# privately: the map's registration): no catkin include or library.
# SHARED, never static: the feature models register themselves from static
# initialisers, which a static archive would drop with the unreferenced objects.
add_library(bayes_imitation_core SHARED
  # features/: scan -> cell: the feature models and their registry
  features/feature_model.cc
  features/feature_model_registry.cc
  features/cones_feature_model.cc
  features/config_feature_model.cc
  features/config_place_feature_model.cc
  features/config_side_feature_model.cc
  features/wall_compass.cc
  features/anchored_wall_odometry.cc
  features/localised_tracker.cc
  features/memory_feature_model.cc
  features/mixture_feature_model.cc
  features/paper_feature_model.cc
  features/phase_feature_model.cc
  features/place_feature_model.cc
  features/place_side_feature_model.cc
  features/scan_resampling.cc
  features/side_weighted_feature_model.cc
  features/trail_feature_model.cc
  # localisation/: where the robot is in a map learned from the teaching
  # (likelihood field, particle filter, map builder, run-time localiser)
  localisation/likelihood_field.cc
  localisation/particle_filter.cc
  localisation/place_localiser.cc
  localisation/place_map.cc
  localisation/place_mapper.cc
  localisation/pose_graph.cc
  localisation/scan_matcher.cc
  # learning/: the CPT (Welford accumulators per cell), learning and provenance
  learning/cell_table.cc
  learning/learn_from_source.cc
  learning/session_learner.cc
  learning/learner.cc
  learning/model.cc
  learning/provenance.cc
  learning/welford.cc
  # inference/: the policy: a decision from a scan and a model
  inference/policy.cc
  inference/backoff_chain.cc
  # explain/: why a decision was taken, where teachers disagree
  explain/conflict.cc
  explain/explain.cc
  # io/: model files, scan logs, robot files, the strict YAML reading
  io/file_line_error.cc
  io/model_file.cc
  io/robot_params.cc
  io/scan_log.cc
  io/yaml_guard.cc
  # runtime/: the one runtime step: the session, its run clock, who drives,
  # velocity limits, the log recorder
  runtime/drive_arbiter.cc
  runtime/imitation_runtime.cc
  runtime/log_recorder.cc
  runtime/run_clock.cc
  runtime/session.cc
  runtime/velocity_limiter.cc
)
target_include_directories(bayes_imitation_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(bayes_imitation_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE Ceres::ceres nanoflann::nanoflann)

install(TARGETS bayes_imitation_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
