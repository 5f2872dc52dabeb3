# core_bench: features per scan (>= 10 M/s), policy step (<= 200 ns) and
# parse + learn of a generated 100 MB scan log (>= 200 k records/s).
add_executable(core_bench ${PROJECT_SOURCE_DIR}/bench/core_bench.cc)
target_link_libraries(core_bench bayes_imitation_core benchmark::benchmark)
install(TARGETS core_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
