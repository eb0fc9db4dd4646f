# Benchmarks of the clinical database (SPEC section 9): motion frames per second through
# the background recording writer, and the dashboard's patient list and progress query on
# a generated database of 10,000 patients and 1,000,000 trials.
find_package(SQLite3 REQUIRED)
egoreach_add_benchmark(bench_database bench_database.cpp)
target_link_libraries(bench_database PRIVATE egoreach::db SQLite::SQLite3)
