# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
include("/work/main/build/tests/unit_tests[1]_include.cmake")
include("/work/main/build/tests/cli_tests[1]_include.cmake")
add_test(verification_tests "/work/main/build/tests/verification_tests")
set_tests_properties(verification_tests PROPERTIES  LABELS "verification" TIMEOUT "1800" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;15;add_test;/work/main/tests/CMakeLists.txt;30;catapult_test_suite;/work/main/tests/CMakeLists.txt;0;")
add_test(integration_tests "/work/main/build/tests/integration_tests")
set_tests_properties(integration_tests PROPERTIES  LABELS "integration" TIMEOUT "1800" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;15;add_test;/work/main/tests/CMakeLists.txt;33;catapult_test_suite;/work/main/tests/CMakeLists.txt;0;")
