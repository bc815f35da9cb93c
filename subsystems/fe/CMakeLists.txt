# The explicit finite-element engine (architecture.md): data-oriented arrays
# of nodes and elements, no Simbody.
add_library(fe STATIC
  deck_contact.cpp
  elastoplastic.cpp
  fe_pin.cpp
  fe_tyre.cpp
  gas_cavity.cpp
  hex8.cpp
  membrane.cpp
  pin_mesh.cpp
  rim_contact.cpp
  simd_target.cpp
  plastic_hex8.cpp
  mooney_rivlin.cpp
  tyre_mesh.cpp
  vtk_writer.cpp
)
target_include_directories(fe PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fe PUBLIC common Eigen3::Eigen)

# The vectorised kernels (kernels.h), compiled once per SIMD target with that
# target's flags and chosen at run time (simd_target.cpp). The first target
# of each list is the widest; the last is the baseline every processor of
# the architecture runs, which also compiles the scalar references. Each
# target's -march is explicit, so that CATAPULT_NATIVE (the rest of the code
# for this machine) leaves the targets as they are named.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(CATAPULT_FE_TARGETS avx512 avx2 sse2)
  set(CATAPULT_FE_FLAGS_avx512 -march=x86-64-v4)
  set(CATAPULT_FE_FLAGS_avx2 -march=x86-64-v3)
  set(CATAPULT_FE_FLAGS_sse2 -march=x86-64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  set(CATAPULT_FE_TARGETS neon)
  set(CATAPULT_FE_FLAGS_neon -march=armv8-a)
else()
  set(CATAPULT_FE_TARGETS generic)
  set(CATAPULT_FE_FLAGS_generic "")
endif()
list(GET CATAPULT_FE_TARGETS -1 CATAPULT_FE_BASELINE)
foreach(target IN LISTS CATAPULT_FE_TARGETS)
  add_library(fe_kernels_${target} OBJECT kernels_target.cpp)
  target_include_directories(fe_kernels_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fe_kernels_${target} PRIVATE CATAPULT_FE_TARGET=${target})
  target_compile_options(fe_kernels_${target} PRIVATE ${CATAPULT_FE_FLAGS_${target}})
  if(target STREQUAL CATAPULT_FE_BASELINE)
    target_compile_definitions(fe_kernels_${target} PRIVATE CATAPULT_FE_BASELINE)
  endif()
  string(TOUPPER ${target} TARGET_UPPER)
  target_compile_definitions(fe PRIVATE CATAPULT_FE_HAS_${TARGET_UPPER})
  target_sources(fe PRIVATE $<TARGET_OBJECTS:fe_kernels_${target}>)
endforeach()
# For the test that the targets share no symbol (tests/check_kernel_symbols.cmake).
set_property(GLOBAL PROPERTY CATAPULT_FE_TARGETS ${CATAPULT_FE_TARGETS})
set_property(GLOBAL PROPERTY CATAPULT_FE_BASELINE ${CATAPULT_FE_BASELINE})
