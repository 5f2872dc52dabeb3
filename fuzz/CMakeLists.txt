# libFuzzer targets (clang 14: -fsanitize=fuzzer,address,undefined), built
# apart from the catkin package by scripts/fuzz:
#   cmake -S fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++-14
# The sources are the product's own, compiled again with the sanitizers.
cmake_minimum_required(VERSION 3.16)
project(bayes_imitation_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(REPO ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)

find_package(yaml-cpp REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)

# Every UB report is a crash, so libFuzzer keeps the input.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link)
add_link_options(${SANITIZE})

# Globs, not lists: the libraries' folders are being rearranged, and every
# source of a library belongs in it.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${REPO}/src/core/*.cc)
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${REPO}/src/sim/*.cc)
file(GLOB_RECURSE SCIP_SOURCES CONFIGURE_DEPENDS ${REPO}/src/urg/scip_codec.cc)

add_library(fuzz_core STATIC ${CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${REPO}/include)
target_link_libraries(fuzz_core PUBLIC Eigen3::Eigen yaml-cpp)

add_library(fuzz_sim STATIC ${SIM_SOURCES})
target_link_libraries(fuzz_sim PUBLIC fuzz_core box2d::box2d PRIVATE urdfdom::urdfdom_model)

add_library(fuzz_scip STATIC ${SCIP_SOURCES})
target_link_libraries(fuzz_scip PUBLIC fuzz_core)

foreach(target scan_log model world scip)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target}_fuzzer PRIVATE BAYES_IMITATION_SOURCE_DIR="${REPO}")
endforeach()
target_link_libraries(scan_log_fuzzer fuzz_core)
target_link_libraries(model_fuzzer fuzz_core)
target_link_libraries(world_fuzzer fuzz_sim)
target_link_libraries(scip_fuzzer fuzz_scip)
