# Sources of core/ik.
target_sources(egoreach_core PRIVATE
  limb_ik.cpp
  limb_pose.cpp
)
