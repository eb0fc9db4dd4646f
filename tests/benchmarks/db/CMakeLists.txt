# Benchmarks of the clinical database (SPEC section 9): motion frames per second through
# the background recording writer, the motion format's size and decoding speed on real
# motion capture, and the dashboard's patient list and progress query on
# a generated database of 10,000 patients and 1,000,000 trials (bench_clinic, shared with
# the dashboard's benchmark).
find_package(SQLite3 REQUIRED)
add_library(egoreach_bench_clinic STATIC bench_clinic.cpp)
target_include_directories(egoreach_bench_clinic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(egoreach_bench_clinic PUBLIC egoreach::db PRIVATE SQLite::SQLite3)
egoreach_target_warnings(egoreach_bench_clinic)
egoreach_add_benchmark(bench_database bench_database.cpp)
target_link_libraries(bench_database PRIVATE egoreach::db egoreach_bench_clinic)
egoreach_add_benchmark(bench_motion_format bench_motion_format.cpp)
target_link_libraries(bench_motion_format PRIVATE egoreach::db egoreach_motion_test_support)
