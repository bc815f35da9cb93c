add_library(study STATIC
  launch.cpp
  outputs.cpp
  stepper.cpp
  study_file.cpp
  sweep.cpp
)
target_link_libraries(study PUBLIC model nlohmann_json::nlohmann_json fmt::fmt Threads::Threads tinyxml2::tinyxml2)

add_executable(catapult main.cpp)
target_link_libraries(catapult PRIVATE study CLI11::CLI11)
set_target_properties(catapult PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
