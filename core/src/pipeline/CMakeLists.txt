target_sources(egoreach_core PRIVATE motion_pipeline.cpp)
