# Sources of core/simulation.
target_sources(egoreach_core PRIVATE
  body_dimensions.cpp
  default_humanoid.cpp
  patient_profile.cpp
  simulated_patient.cpp
)
