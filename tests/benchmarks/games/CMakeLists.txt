# Benchmarks of the games in a headset (SPEC section 9): a headset frame's CPU time outside
# the GPU on an OpenXR runtime (run with XR_RUNTIME_JSON set, e.g. to the simulated one).
egoreach_add_benchmark(bench_headset_frame bench_headset_frame.cpp)
target_link_libraries(bench_headset_frame PRIVATE egoreach::xr)
