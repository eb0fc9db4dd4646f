# Sources of core/motion.
target_sources(egoreach_core PRIVATE
  bvh_channel.cpp
  bvh_motion.cpp
  bvh_reader.cpp
  bvh_writer.cpp
  euler_angles.cpp
)
