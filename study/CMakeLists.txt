add_library(study STATIC
  cosim/coupling.cpp
  cosim/fe_pin_link.cpp
  cosim/fe_tyre_set.cpp
  cosim/worker_pool.cpp
  distributions.cpp
  background_rows.cpp
  energy_books.cpp
  envelope.cpp
  fd_nlp.cpp
  interrupt.cpp
  launch.cpp
  launch_events.cpp
  launch_setup.cpp
  launch_summary.cpp
  monte_carlo.cpp
  optimization_file.cpp
  optimize.cpp
  outputs.cpp
  recorder.cpp
  run_metrics.cpp
  statistics.cpp
  stepper.cpp
  study_file.cpp
  study_schema.cpp
  sweep.cpp
  xml_input.cpp
)
target_link_libraries(study PUBLIC model nlohmann_json::nlohmann_json fmt::fmt Threads::Threads tinyxml2::tinyxml2 PkgConfig::IPOPT)

add_executable(catapult main.cpp)
# Sweeps over MPI ranks (study/sweep_mpi.h) when OpenMPI is there. MPI is
# linked ahead of `study`: Debian's Ipopt brings the sequential MUMPS, whose
# library carries its own stub MPI_Comm_rank (always rank 0); loaded before
# OpenMPI it answered for it, and every rank took itself for rank 0.
if(CATAPULT_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(catapult PRIVATE sweep_mpi.cpp)
  target_link_libraries(catapult PRIVATE MPI::MPI_CXX)
  target_compile_definitions(catapult PRIVATE CATAPULT_HAVE_MPI)
endif()
target_link_libraries(catapult PRIVATE study CLI11::CLI11)
set_target_properties(catapult PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
