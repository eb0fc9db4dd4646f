# Google Benchmark executables: built by default, never run by CTest (timings on shared
# machines are noisy). See the README for how to run them and what they measured.
find_package(benchmark REQUIRED)

function(egoreach_add_benchmark name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(${name} PRIVATE egoreach::core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE EGOREACH_MOCAP_DIR="${EGOREACH_MOCAP_DIR}")
  egoreach_target_warnings(${name})
endfunction()

egoreach_add_benchmark(bench_motion_pipeline core/bench_motion_pipeline.cpp)
egoreach_add_benchmark(bench_upper_body_solver core/bench_upper_body_solver.cpp)
add_subdirectory(db)
add_subdirectory(games)
add_subdirectory(ui)
