#pragma once
// A private, read-only view of an SQLite database and its write-ahead log, for a
// database that no live connection is using: the -wal is read (never replayed into the
// database file), its index lives in this connection's memory instead of the -shm file,
// no file is created, written, truncated or deleted, and no lock above SHARED is taken.
// So a log can be examined (does it belong to the database?) and the database read from
// read-only media, leaving every file byte for byte as it was.
//
// Use: open "file:<path>?mode=ro&vfs=<private_view_vfs()>" (an SQLite URI).

namespace egoreach::db::detail {

// The name of the SQLite VFS that gives such views; registered on first use.
const char* private_view_vfs();

}  // namespace egoreach::db::detail
