# Sources of core/calibration.
target_sources(egoreach_core PRIVATE
  calibration_run.cpp
  efficiency_study.cpp
  gain_policy.cpp
  psi_method.cpp
  psychometric.cpp
  psychometric_fit.cpp
  simulated_observer.cpp
  staircase.cpp
)
