include(GoogleTest)

# One executable per CTest label. Unit and CLI cases are registered one by
# one; the integration and verification suites share expensive launches
# between their cases (SetUpTestSuite), so each runs as one CTest test.
function(catapult_test_suite name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE study GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CATAPULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CATAPULT_BINARY="$<TARGET_FILE:catapult>")
  if(label STREQUAL "unit" OR label STREQUAL "cli")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 1800)
  endif()
endfunction()

catapult_test_suite(unit_tests unit
  test_aerodynamics.cpp
  test_analytic_tyre.cpp
  test_atomic_file.cpp
  test_cg_shift.cpp
  test_cosim.cpp
  test_editor.cpp
  test_fd_nlp.cpp
  test_linear_motor.cpp
  test_monte_carlo.cpp
  test_oleo_strut.cpp
  test_reader.cpp
  test_release_element.cpp
  test_simbody_abi.cpp
  test_stepper.cpp
  test_strict_xml.cpp
  test_study_schema.cpp
  test_tail_bumper.cpp
  test_units.cpp
  test_window_peak.cpp
)
catapult_test_suite(fe_unit_tests unit
  fe/test_deck_contact.cpp
  fe/test_elastoplastic.cpp
  fe/test_gas_cavity.cpp
  fe/test_hex8.cpp
  fe/test_membrane.cpp
  fe/test_mooney_rivlin.cpp
  fe/test_pin_mesh.cpp
  fe/test_plastic_hex8.cpp
  fe/test_plastic_hex8_kernel.cpp
  fe/test_rim_contact.cpp
  fe/test_simd_target.cpp
  fe/test_tyre_mesh.cpp
  fe/test_vtk_writer.cpp
)
# The FE kernels of each SIMD target define no symbol outside their own
# namespace (subsystems/fe/kernels.h).
get_property(fe_targets GLOBAL PROPERTY CATAPULT_FE_TARGETS)
get_property(fe_baseline GLOBAL PROPERTY CATAPULT_FE_BASELINE)
set(fe_objects "")
foreach(target IN LISTS fe_targets)
  list(APPEND fe_objects $<TARGET_OBJECTS:fe_kernels_${target}>)
endforeach()
add_test(NAME fe_kernel_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DTARGETS=${fe_targets}" "-DOBJECTS=${fe_objects}"
          -DBASELINE=${fe_baseline} -P ${PROJECT_SOURCE_DIR}/tests/check_kernel_symbols.cmake)
set_tests_properties(fe_kernel_symbols PROPERTIES LABELS unit)
catapult_test_suite(fe_verification_tests verification
  fe/test_fe_pin.cpp
  fe/test_fe_tyre.cpp
  fe/test_tyre_deep_press.cpp
  fe/test_tyre_relation.cpp
  fe/test_tyre_subcycling.cpp
  test_pin_calibration.cpp
)
catapult_test_suite(verification_tests verification
  test_convergence.cpp
)
catapult_test_suite(integration_tests integration
  test_background_rows.cpp
  test_envelope.cpp
  test_equilibrium.cpp
  test_launch.cpp
  test_sweep.cpp
)
# The optimiser on short reduced launches.
catapult_test_suite(optimize_tests integration
  test_optimize.cpp
)
catapult_test_suite(fe_integration_tests integration
  test_fe_launch.cpp
)
# The seed's Table 2 at both fidelities to 3.8 s: slow (full-fidelity
# launches of minutes), run by scripts/test.sh with the rest; -LE slow skips it.
catapult_test_suite(table2_fidelity_tests slow
  test_table2_fidelity.cpp
)
# The FE tyres' bead regions subcycled against one step for every element,
# on whole full-fidelity launches (slow, like the Table 2 launches).
catapult_test_suite(subcycling_launch_tests slow
  test_subcycling_launch.cpp
)
catapult_test_suite(cli_tests cli
  test_cli.cpp
)
add_dependencies(cli_tests catapult)
# scripts/plot.py on sweep folders made with the catapult binary (the script
# finds a Python with matplotlib itself).
add_test(NAME plot_sweep COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/test_plot_sweep.py)
set_tests_properties(plot_sweep PROPERTIES LABELS cli ENVIRONMENT "CATAPULT_BIN=$<TARGET_FILE:catapult>")
# scripts/compare_fidelity.py on sweep folders made with the catapult binary.
add_test(NAME compare_fidelity COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/test_compare_fidelity.py)
set_tests_properties(compare_fidelity PROPERTIES LABELS cli ENVIRONMENT "CATAPULT_BIN=$<TARGET_FILE:catapult>")
if(CATAPULT_WITH_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(cli_tests PRIVATE CATAPULT_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# GCC bug 105593 (see the top-level CMakeLists.txt): Eigen's AVX-512 dense
# solvers inlined into these files draw a false "'__Y' is used uninitialized".
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
  set_source_files_properties(test_convergence.cpp fe/test_membrane.cpp fe/test_hex8.cpp fe/test_plastic_hex8.cpp test_optimize.cpp PROPERTIES COMPILE_OPTIONS -Wno-uninitialized)
endif()
