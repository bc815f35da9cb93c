# The FE engine and its unit tests built for ARM64 (the neon SIMD target,
# subsystems/fe/kernels.h) on an x86-64 machine, run under qemu
# (scripts/test_arm64.sh). The FE engine needs no library but Eigen, whose
# headers are the same on every architecture; GoogleTest is built from
# Debian's sources (libgtest-dev ships them in /usr/src/googletest).
cmake_minimum_required(VERSION 3.16)
project(catapult_fe_arm64 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
get_filename_component(CATAPULT_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(PROJECT_SOURCE_DIR ${CATAPULT_ROOT})
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_library(Eigen3::Eigen INTERFACE IMPORTED)
set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)

set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
add_subdirectory(/usr/src/googletest googletest EXCLUDE_FROM_ALL)

add_subdirectory(${CATAPULT_ROOT}/subsystems/common common)
add_subdirectory(${CATAPULT_ROOT}/subsystems/fe fe)

# The FE unit tests (the list of tests/CMakeLists.txt's fe_unit_tests).
set(dir ${CATAPULT_ROOT}/tests/fe)
add_executable(fe_unit_tests_arm64
  ${dir}/test_deck_contact.cpp ${dir}/test_elastoplastic.cpp ${dir}/test_gas_cavity.cpp ${dir}/test_hex8.cpp
  ${dir}/test_membrane.cpp ${dir}/test_mooney_rivlin.cpp ${dir}/test_pin_mesh.cpp ${dir}/test_plastic_hex8.cpp
  ${dir}/test_plastic_hex8_kernel.cpp   ${dir}/test_rim_contact.cpp ${dir}/test_simd_target.cpp ${dir}/test_tyre_mesh.cpp ${dir}/test_vtk_writer.cpp)
target_include_directories(fe_unit_tests_arm64 PRIVATE ${CATAPULT_ROOT})
target_link_libraries(fe_unit_tests_arm64 PRIVATE fe gtest gtest_main)
