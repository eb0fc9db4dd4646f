target_sources(egoreach_core PRIVATE
  skeleton.cpp
  pose.cpp
  humanoid.cpp
)
