# Sources of core/simulation.
target_sources(egoreach_core PRIVATE
  default_humanoid.cpp
  patient_profile.cpp
  simulated_patient.cpp
)
