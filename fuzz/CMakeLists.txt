# libFuzzer targets (CATAPULT_FUZZ=ON, Clang; scripts/fuzz.sh builds and runs
# them): the model reader, the --set parser, the study readers.
foreach(target fuzz_model_reader fuzz_set_parser fuzz_study_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE study)
  target_compile_definitions(${target} PRIVATE CATAPULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
