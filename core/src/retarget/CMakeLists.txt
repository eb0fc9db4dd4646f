target_sources(egoreach_core PRIVATE
  pose_transfer.cpp
  retargeter.cpp
)
