# wall_bench: one decision of the config_side model per scan, target <= 50 us
# on one core, beside the config model's decision.
add_executable(wall_bench ${PROJECT_SOURCE_DIR}/bench/wall_bench.cc)
target_link_libraries(wall_bench bayes_imitation_core benchmark::benchmark)
install(TARGETS wall_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
