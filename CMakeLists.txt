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
# No -march=native by default: the binary runs on any processor of its
# architecture (a sweep's MPI ranks may run on other nodes than the one that
# built it). The FE kernels are compiled for each SIMD target and chosen at
# run time (subsystems/fe/kernels.h); CATAPULT_NATIVE=ON compiles the rest
# of the code for the building machine as well.
option(CATAPULT_NATIVE "Compile for the building machine's processor (-march=native)" OFF)
if(CATAPULT_NATIVE)
  # GCC 12.0–12.2 then warns "'__Y' may be used uninitialized" inside its own
  # avx512fintrin.h where Eigen's AVX-512 code is inlined: a false positive,
  # GCC bug 105593 (silenced below).
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -march=native" CACHE STRING "Release flags" FORCE)
else()
  set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags" FORCE)
endif()

# Nor in the other optimised build types (RelWithDebInfo, as the sanitizer
# build uses, MinSizeRel): tests/test_simbody_abi.cpp fails where it is.
foreach(config RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()

option(CATAPULT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CATAPULT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CATAPULT_WITH_MPI "catapult sweep over MPI ranks (OpenMPI)" ON)

find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
if(CATAPULT_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(WARNING "CATAPULT_WITH_MPI: no MPI found (libopenmpi-dev); catapult sweep runs on threads only")
  endif()
endif()

# The libFuzzer targets of fuzz/ (Clang; scripts/fuzz.sh), every file we
# compile with AddressSanitizer and UndefinedBehaviorSanitizer (the libraries
# from Debian stay as they are).
option(CATAPULT_FUZZ "Build the libFuzzer targets (Clang)" OFF)
if(CATAPULT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer on every file we compile
# (scripts/test.sh --sanitize builds build-sanitize/ with it and runs the
# unit and verification tests; the libraries from Debian stay as they are).
option(CATAPULT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# UndefinedBehaviorSanitizer's checks stay recoverable so that
# tests/sanitizer/ubsan.supp can pass over what Simbody's own headers do;
# UBSAN_OPTIONS=halt_on_error=1 makes every other report fatal.
if(CATAPULT_SANITIZE AND NOT CATAPULT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# GCC bug 105593 (the false "may be used uninitialized" in avx512fintrin.h,
# where the AVX-512 kernels or Eigen's AVX-512 code are inlined), fixed in 12.3.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_subdirectory(subsystems)
add_subdirectory(model)
add_subdirectory(study)

if(CATAPULT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(CATAPULT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CATAPULT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
