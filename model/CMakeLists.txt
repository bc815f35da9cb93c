add_library(model STATIC
  builder.cpp
  describe.cpp
  editor.cpp
  fe_pin.cpp
  fe_tyres.cpp
  hookup.cpp
  reader.cpp
  schema.cpp
  schema_xsd.cpp
  spec.cpp
  strict_xml.cpp
  units.cpp
)
target_link_libraries(model PUBLIC subsystems tinyxml2::tinyxml2 fmt::fmt)
