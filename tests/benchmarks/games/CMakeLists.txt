# The simulated OpenXR runtime's CPU time per frame (SPEC section 9: a frame outside the GPU
# under 1 ms at 90 Hz), through the standard loader.
egoreach_add_benchmark(bench_simxr_frame bench_simxr_frame.cpp)
target_link_libraries(bench_simxr_frame PRIVATE egoreach_simxr_test_client)
target_include_directories(bench_simxr_frame PRIVATE ${PROJECT_SOURCE_DIR}/games/simxr/include)
target_compile_definitions(bench_simxr_frame PRIVATE
  EGOREACH_SIMXR_MANIFEST="${PROJECT_BINARY_DIR}/bin/egoreach-simxr.json")
target_compile_options(bench_simxr_frame PRIVATE -Wno-missing-field-initializers)
add_dependencies(bench_simxr_frame egoreach_simxr)

# Benchmarks of the games in a headset (SPEC section 9): a headset frame's CPU time outside
# the GPU on an OpenXR runtime (run with XR_RUNTIME_JSON set, e.g. to the simulated one).
egoreach_add_benchmark(bench_headset_frame bench_headset_frame.cpp)
target_link_libraries(bench_headset_frame PRIVATE egoreach::xr)
