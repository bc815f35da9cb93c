add_subdirectory(common)
add_subdirectory(fe)

add_library(subsystems STATIC
  aerodynamics.cpp
  airframe_force.cpp
  analytic_tyre.cpp
  catapult_force.cpp
  gear_force.cpp
  holdback_force.cpp
  linear_motor.cpp
  oleo_strut.cpp
  release_element.cpp
  tail_bumper.cpp
  tail_bumper_force.cpp
)
target_include_directories(subsystems PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(subsystems PUBLIC fe ${Simbody_LIBRARIES} Eigen3::Eigen)
target_include_directories(subsystems SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
