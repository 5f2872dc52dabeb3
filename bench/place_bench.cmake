# place_bench: one decision of the place model (filter + policy) per scan,
# target <= 50 us on one core, beside the config model's decision.
add_executable(place_bench ${PROJECT_SOURCE_DIR}/bench/place_bench.cc)
target_link_libraries(place_bench bayes_imitation_core benchmark::benchmark)
install(TARGETS place_bench RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
