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
