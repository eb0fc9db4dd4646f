include(EgoReachTesting)

add_subdirectory(core)
add_subdirectory(db)
add_subdirectory(games)
add_subdirectory(app)
add_subdirectory(therapist-ui)
add_subdirectory(package)
add_subdirectory(benchmarks)
