# egoreach::db: the clinical database (Qt6 Core + Sql). Sources are listed here.
# SQLite through QSQLITE by default, PostgreSQL through QPSQL; the raw sqlite3 handle is
# used for the online backup API, libsodium for Argon2id password hashes, zstd and zlib's
# CRC-32 for the compact motion recordings.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)

add_library(egoreach_db STATIC
  src/accounts.cpp
  src/assessments.cpp
  src/built_in_scoring.cpp
  src/audit_log.cpp
  src/calibrations.cpp
  src/csv_export.cpp
  src/damage_record.cpp
  src/database.cpp
  src/database_file_probe.cpp
  src/database_location.cpp
  src/demo_clinic.cpp
  src/dialect.cpp
  src/fhir_export.cpp
  src/fhir_questionnaire.cpp
  src/instrument_definitions.cpp
  src/maintenance.cpp
  src/motion_bvh_export.cpp
  src/motion_decoder.cpp
  src/motion_encoder.cpp
  src/motion_format.cpp
  src/motion_format_v1.cpp
  src/motion_hierarchy.cpp
  src/motion_migration.cpp
  src/password_hasher.cpp
  src/patient_record.cpp
  src/patients.cpp
  src/pg_password_file.cpp
  src/principal.cpp
  src/program_gain.cpp
  src/programs.cpp
  src/questionnaires.cpp
  src/recording_writer.cpp
  src/rotation_vector.cpp
  src/row_checksums.cpp
  src/schema.cpp
  src/session_lease.cpp
  src/sessions.cpp
  src/sql.cpp
  src/sqlite_private_view.cpp
  src/staircase_runs.cpp
  src/trials.cpp
  src/wal_file.cpp
)
add_library(egoreach::db ALIAS egoreach_db)

target_include_directories(egoreach_db
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(egoreach_db
  PUBLIC egoreach::core Qt6::Core Qt6::Sql
  PRIVATE SQLite::SQLite3 PkgConfig::SODIUM PkgConfig::ZSTD ZLIB::ZLIB Threads::Threads)
set_target_properties(egoreach_db PROPERTIES POSITION_INDEPENDENT_CODE ON)
egoreach_target_warnings(egoreach_db)
