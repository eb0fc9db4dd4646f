# The dashboard's patient list and progress page on the benchmarks' clinic (10,000
# patients, 1,000,000 trials; SPEC section 9).
egoreach_add_benchmark(bench_dashboard bench_dashboard.cpp)
target_link_libraries(bench_dashboard PRIVATE egoreach::therapist_ui egoreach_bench_clinic)
