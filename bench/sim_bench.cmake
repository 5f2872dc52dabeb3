# sim_bench: cost of a 161-beam scan, of a physics step, and the headless
# real-time factor on scenario 1 (target >= 3000x on one core).
add_executable(sim_bench ${PROJECT_SOURCE_DIR}/bench/sim_bench.cc)
target_link_libraries(sim_bench bayes_imitation_sim bayes_imitation_hal benchmark::benchmark)
target_compile_definitions(sim_bench PRIVATE BAYES_IMITATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS sim_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
