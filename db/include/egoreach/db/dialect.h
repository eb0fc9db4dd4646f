#pragma once
// Dialect: every difference between SQLite and PostgreSQL SQL lives here (column types,
// auto-increment keys, STRICT tables, per-connection settings, write transactions, the
// schema-version store, append-only triggers), so the repositories' SQL is one text
// that runs on both.

#include <string>
#include <string_view>
#include <vector>

namespace egoreach::db {

// A new CHECK on one column of a table, with columns added (portable DDL placeholders).
struct ColumnCheckChange {
  std::string table;
  std::string column;
  std::string check;         // the column's new CHECK expression
  std::string table_ddl;     // the whole new definition, "{TABLE}" for the table's name
  std::string kept_columns;  // the columns the table had, comma-separated
  std::vector<std::string> added_columns;  // "name type [constraints]"
  std::vector<std::string> indexes;        // the table's CREATE INDEX statements
};

enum class Backend { kSqlite, kPostgres };

class Dialect {
 public:
  explicit Dialect(Backend backend) : backend_(backend) {}

  Backend backend() const { return backend_; }
  const char* qt_driver() const;  // "QSQLITE" or "QPSQL"

  // Expands the portable DDL placeholders {PK} {INT} {REAL} {TEXT} {BLOB} and {STRICT}
  // (the table options after the closing parenthesis).
  std::string expand_ddl(std::string_view ddl) const;

  // Statements run on every new read-write connection (SQLite PRAGMAs).
  std::vector<std::string> connection_setup(int busy_timeout_ms) const;
  // Starts a transaction that will write: SQLite takes the write lock at once so two
  // processes never deadlock upgrading a read lock (which fails with SQLITE_BUSY at once,
  // ignoring the busy timeout).
  std::string begin_write() const;

  // The schema version: PRAGMA user_version on SQLite, a one-row table on PostgreSQL.
  std::vector<std::string> version_store_setup() const;
  std::string read_version() const;
  std::string write_version(int version) const;
  // A query giving 1 when the version store exists (empty on SQLite: it always does).
  std::string version_store_exists() const;
  // The names of the tables of the database (not the engine's own).
  std::string list_tables() const;
  // The SQLite header's application id: the query, and a statement setting it (both empty
  // on PostgreSQL, which has none).
  std::string read_application_id() const;
  std::string stamp_application_id(int id) const;
  // Serialises concurrent migrations inside the migration transaction (empty: none needed,
  // BEGIN IMMEDIATE already does it on SQLite).
  std::string lock_for_migration() const;

  // Changes a column's CHECK and adds columns. SQLite cannot alter a constraint: a copy of
  // the table is created from table_ddl, the rows copied, the table dropped, the copy renamed
  // and its indexes created again (run with foreign keys off, see foreign_keys()).
  // PostgreSQL drops and adds the column's constraint "<table>_<column>_check" (the name it
  // gave the column's inline CHECK) and adds the columns.
  std::vector<std::string> replace_column_check(const ColumnCheckChange& change) const;
  // Turns foreign key enforcement on or off for the connection, outside any transaction
  // (empty on PostgreSQL, whose DDL keeps references), and lists every row whose reference
  // is broken: table, rowid, referred table (empty on PostgreSQL, which never lets one in).
  std::string foreign_keys(bool on) const;
  std::string foreign_key_check() const;

  // Statements that make `table` append-only: UPDATE and DELETE abort inside the database.
  std::vector<std::string> append_only_guard(std::string_view table) const;

  // Liveness lease of a running session on PostgreSQL (advisory locks held by the
  // connection, released by the server when the process dies). Empty on SQLite, which
  // uses a lock file (see session_lease.h).
  std::string try_lease(std::string_view key_placeholder) const;
  std::string release_lease(std::string_view key_placeholder) const;

 private:
  Backend backend_;
};

}  // namespace egoreach::db
