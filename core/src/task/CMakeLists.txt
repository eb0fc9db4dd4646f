# Sources of core/task.
target_sources(egoreach_core PRIVATE
  air_target.cpp
  body_target.cpp
  dwell_timer.cpp
  self_contact.cpp
  thesis_targets.cpp
  thesis_task.cpp
  trial_record.cpp
)
