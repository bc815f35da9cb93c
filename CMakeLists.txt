cmake_minimum_required(VERSION 3.16)
project(catapult LANGUAGES CXX VERSION 0.1)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# No -DNDEBUG: Debian's Simbody headers change class layouts with NDEBUG
# (their debug members), and a mismatch with the library crashes in
# realizeTopology().
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags" FORCE)

option(CATAPULT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CATAPULT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(subsystems)
add_subdirectory(model)
add_subdirectory(study)

if(CATAPULT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(CATAPULT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
