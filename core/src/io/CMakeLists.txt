# Sources of core/io.
target_sources(egoreach_core PRIVATE
  atomic_file.cpp
  excerpt.cpp
  text_file.cpp
)
