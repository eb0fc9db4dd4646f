# The shared game framework.
target_sources(egoreach_games PRIVATE
  game_parameters.cpp
  questionnaire_form.cpp
  scene.cpp
  session_runner.cpp
  simulated_input.cpp
  simulated_subject.cpp
  target_sequence_trial.cpp
)
