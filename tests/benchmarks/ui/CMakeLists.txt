# The dashboard's patient list and progress page on the benchmarks' clinic (10,000
# patients, 1,000,000 trials; SPEC section 9).
egoreach_add_benchmark(bench_dashboard bench_dashboard.cpp)
target_link_libraries(bench_dashboard PRIVATE egoreach::therapist_ui egoreach_bench_clinic)
# The PDF progress report of a patient's 100 sessions (SPEC section 9: under 2 s).
egoreach_add_benchmark(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE egoreach::report)
