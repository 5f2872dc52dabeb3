# The product's sources compiled again with clang 14, AddressSanitizer and
# UndefinedBehaviorSanitizer, apart from the catkin package:
#   cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14
# - libFuzzer targets (-fsanitize=fuzzer): scripts/fuzz;
# - the unit tests that need no ROS and no tool executable, on the same
#   sanitized libraries (target sanitized_tests, run by ctest): scripts/test
#   --sanitize. Every sanitizer report aborts, so a report fails the test.
cmake_minimum_required(VERSION 3.16)
# -O1 with line tables: what the sanitizers' documentation recommends, and
# faster to compile than -O2 -g (CI builds all of it).
set(CMAKE_CXX_FLAGS_INIT "-O1 -gline-tables-only")
project(bayes_imitation_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(REPO ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

find_package(yaml-cpp REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(Ceres REQUIRED)      # the core's map registration
find_package(nanoflann REQUIRED)

# Every UB report is a crash, so libFuzzer keeps the input.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link)
add_link_options(${SANITIZE})

# Globs, not lists: the libraries' folders are being rearranged, and every
# source of a library belongs in it.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${REPO}/src/core/*.cc)
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${REPO}/src/sim/*.cc)
file(GLOB_RECURSE SCIP_SOURCES CONFIGURE_DEPENDS ${REPO}/src/urg/scip_codec.cc)
file(GLOB_RECURSE HAL_SOURCES CONFIGURE_DEPENDS ${REPO}/src/hal/*.cc)
file(GLOB_RECURSE EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${REPO}/src/experiments/*.cc)
file(GLOB_RECURSE URG_SOURCES CONFIGURE_DEPENDS ${REPO}/src/urg/*.cc)
list(FILTER URG_SOURCES EXCLUDE REGEX "(urg_emulator_main|world_scene)\\.cc$")
file(GLOB_RECURSE WORLD_SCENE_SOURCES CONFIGURE_DEPENDS ${REPO}/src/urg/world_scene.cc)
file(GLOB_RECURSE SERIAL_SOURCES CONFIGURE_DEPENDS ${REPO}/src/serial/*.cc)
file(GLOB_RECURSE ARCOS_CODEC_SOURCES CONFIGURE_DEPENDS ${REPO}/src/arcos/arcos_codec.cc)
file(GLOB_RECURSE ARCOS_SOURCES CONFIGURE_DEPENDS ${REPO}/src/arcos/*.cc)
list(FILTER ARCOS_SOURCES EXCLUDE REGEX "(arcos_emulator_main|arcos_emulator|robot_world)\\.cc$")
file(GLOB_RECURSE ARCOS_EMULATOR_SOURCES CONFIGURE_DEPENDS ${REPO}/src/arcos/arcos_emulator.cc
     ${REPO}/src/arcos/robot_world.cc)

# SHARED as in the package: the feature models register themselves from static
# initialisers, which a static archive would drop with unreferenced objects.
add_library(fuzz_core SHARED ${CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${REPO}/include)
target_link_libraries(fuzz_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE Ceres::ceres nanoflann::nanoflann)

add_library(fuzz_sim STATIC ${SIM_SOURCES})
target_link_libraries(fuzz_sim PUBLIC fuzz_core box2d::box2d PRIVATE urdfdom::urdfdom_model)

add_library(fuzz_scip STATIC ${SCIP_SOURCES})
target_link_libraries(fuzz_scip PUBLIC fuzz_core)

add_library(fuzz_arcos_codec STATIC ${ARCOS_CODEC_SOURCES})
target_link_libraries(fuzz_arcos_codec PUBLIC fuzz_core)

foreach(target scan_log model world scip arcos)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target}_fuzzer PRIVATE BAYES_IMITATION_SOURCE_DIR="${REPO}")
endforeach()
target_link_libraries(scan_log_fuzzer fuzz_core)
target_link_libraries(model_fuzzer fuzz_core)
target_link_libraries(world_fuzzer fuzz_sim)
target_link_libraries(scip_fuzzer fuzz_scip)
target_link_libraries(arcos_fuzzer fuzz_arcos_codec)

# --- sanitized unit tests --------------------------------------------------
option(SANITIZED_TESTS "build the unit tests against the sanitized libraries" ON)
if(SANITIZED_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_library(fuzz_hal STATIC ${HAL_SOURCES})
  target_link_libraries(fuzz_hal PUBLIC fuzz_core)
  add_library(fuzz_experiments STATIC ${EXPERIMENTS_SOURCES})
  target_link_libraries(fuzz_experiments PUBLIC fuzz_sim fuzz_hal Threads::Threads)
  add_library(fuzz_serial STATIC ${SERIAL_SOURCES})
  target_include_directories(fuzz_serial PUBLIC ${REPO}/include)
  add_library(fuzz_urg STATIC ${URG_SOURCES})
  target_link_libraries(fuzz_urg PUBLIC fuzz_core fuzz_serial Threads::Threads)
  add_library(fuzz_arcos STATIC ${ARCOS_SOURCES})
  target_link_libraries(fuzz_arcos PUBLIC fuzz_core fuzz_serial yaml-cpp Threads::Threads)
  add_library(fuzz_arcos_emulator STATIC ${ARCOS_EMULATOR_SOURCES})
  target_link_libraries(fuzz_arcos_emulator PUBLIC fuzz_arcos fuzz_sim fuzz_urg Threads::Threads)
  add_library(fuzz_world_scene STATIC ${WORLD_SCENE_SOURCES})
  target_link_libraries(fuzz_world_scene PUBLIC fuzz_urg fuzz_sim)

  add_custom_target(sanitized_tests)
  # sanitized_test(NAME SOURCE LIBRARY...): one gtest, run from the source tree.
  function(sanitized_test name source)
    add_executable(${name} ${REPO}/test/${source})
    target_include_directories(${name} PRIVATE ${REPO}/test/core ${REPO}/test/urg ${REPO}/test/arcos)
    target_link_libraries(${name} ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE BAYES_IMITATION_SOURCE_DIR="${REPO}"
                               TEST_MODELS_DIR="${REPO}/test/core/models")
    add_test(NAME ${name} COMMAND ${name})
    add_dependencies(sanitized_tests ${name})
  endfunction()
  foreach(unit cell_table conflict explain feature_model_registry learn_from_source learner model_file paper_feature_model policy
          provenance scan_log scan_resampling welford extended_models phase_feature_model policy_extensions
          side_weighted_feature_model drive_arbiter velocity_limiter session imitation_runtime registration)
    sanitized_test(core_${unit}_test core/${unit}_test.cpp fuzz_core)
  endforeach()
  foreach(unit diff_drive laser policy_loop robot_params simulator velocity_script world)
    sanitized_test(sim_${unit}_test sim/${unit}_test.cpp fuzz_sim fuzz_hal)
  endforeach()
  foreach(unit clearance evaluation route scripted_operator trial_monitor)
    sanitized_test(experiments_${unit}_test experiments/${unit}_test.cpp fuzz_experiments)
  endforeach()
  foreach(unit scip_codec clock_sync serial_port emulator_control urg_emulator urg_session urg_driver)
    sanitized_test(urg_${unit}_test urg/${unit}_test.cpp fuzz_urg)
  endforeach()
  sanitized_test(urg_world_scene_test urg/world_scene_test.cpp fuzz_world_scene)
  foreach(unit arcos_codec arcos_params odometry)
    sanitized_test(arcos_${unit}_test arcos/${unit}_test.cpp fuzz_arcos)
  endforeach()
  foreach(unit arcos_emulator arcos_driver)
    sanitized_test(arcos_${unit}_test arcos/${unit}_test.cpp fuzz_arcos_emulator)
  endforeach()
endif()
