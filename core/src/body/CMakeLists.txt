target_sources(egoreach_core PRIVATE
  body_builder.cpp
  body_calibration.cpp
  body_model.cpp
  body_state.cpp
  surface_landmarks.cpp
  triangle_batch.cpp
)
# The closest-point kernel of every frame: vectorised at -O3 once FP ops may be computed
# speculatively (it evaluates every candidate unconditionally, so nothing traps unseen).
set_source_files_properties(triangle_batch.cpp TARGET_DIRECTORY egoreach_core
  PROPERTIES COMPILE_OPTIONS "-O3;-fno-trapping-math")
