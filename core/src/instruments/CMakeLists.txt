# Sources of core/instruments.
target_sources(egoreach_core PRIVATE
  catalogue.cpp
  instrument.cpp
  instrument_reader.cpp
  scoring.cpp
)
