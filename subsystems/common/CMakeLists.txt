# What every layer uses and that is no physics: the atomic file writer.
add_library(common STATIC
  atomic_file.cpp
)
target_include_directories(common PUBLIC ${PROJECT_SOURCE_DIR})
