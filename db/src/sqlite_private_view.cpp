#include "sqlite_private_view.h"

#include <atomic>
#include <cstring>
#include <mutex>
#include <vector>

#include <sqlite3.h>

namespace egoreach::db::detail {

namespace {

// Every file of such a connection: the default VFS's file, wrapped. The database and
// its -wal are read-only; SQLite's own temporary files (sorting) pass through.
struct ViewFile {
  sqlite3_file base;  // first: SQLite sees a ViewFile as an sqlite3_file
  sqlite3_file* real;
  bool read_only;
  std::vector<void*>* wal_index;  // heap regions replacing the -shm mapping
};

sqlite3_vfs* g_real = nullptr;

sqlite3_file* real_of(sqlite3_file* f) {
  return reinterpret_cast<ViewFile*>(f)->real;
}

int file_close(sqlite3_file* f) {
  ViewFile* v = reinterpret_cast<ViewFile*>(f);
  const int rc = v->real->pMethods != nullptr ? v->real->pMethods->xClose(v->real) : SQLITE_OK;
  if (v->wal_index != nullptr) {
    for (void* region : *v->wal_index)
      sqlite3_free(region);
    delete v->wal_index;
  }
  sqlite3_free(v->real);
  return rc;
}
int file_read(sqlite3_file* f, void* buf, int n, sqlite3_int64 offset) {
  return real_of(f)->pMethods->xRead(real_of(f), buf, n, offset);
}
int file_write(sqlite3_file* f, const void* buf, int n, sqlite3_int64 offset) {
  if (reinterpret_cast<ViewFile*>(f)->read_only)
    return SQLITE_READONLY;
  return real_of(f)->pMethods->xWrite(real_of(f), buf, n, offset);
}
int file_truncate(sqlite3_file* f, sqlite3_int64 size) {
  if (reinterpret_cast<ViewFile*>(f)->read_only)
    return SQLITE_READONLY;
  return real_of(f)->pMethods->xTruncate(real_of(f), size);
}
int file_sync(sqlite3_file* f, int flags) {
  if (reinterpret_cast<ViewFile*>(f)->read_only)
    return SQLITE_OK;  // nothing was written
  return real_of(f)->pMethods->xSync(real_of(f), flags);
}
int file_size(sqlite3_file* f, sqlite3_int64* size) {
  return real_of(f)->pMethods->xFileSize(real_of(f), size);
}
// SHARED at most: a reserved or exclusive lock would be the start of a write (or of the
// checkpoint SQLite attempts when the last connection closes).
int file_lock(sqlite3_file* f, int level) {
  if (reinterpret_cast<ViewFile*>(f)->read_only && level > SQLITE_LOCK_SHARED)
    return SQLITE_BUSY;
  return real_of(f)->pMethods->xLock(real_of(f), level);
}
int file_unlock(sqlite3_file* f, int level) {
  return real_of(f)->pMethods->xUnlock(real_of(f), level);
}
int file_check_reserved(sqlite3_file* f, int* out) {
  return real_of(f)->pMethods->xCheckReservedLock(real_of(f), out);
}
int file_control(sqlite3_file* f, int op, void* arg) {
  return real_of(f)->pMethods->xFileControl(real_of(f), op, arg);
}
int file_sector_size(sqlite3_file* f) {
  return real_of(f)->pMethods->xSectorSize(real_of(f));
}
int file_device(sqlite3_file* f) {
  return real_of(f)->pMethods->xDeviceCharacteristics(real_of(f));
}

// The wal-index in this connection's memory (as SQLite keeps it in exclusive locking
// mode): only this connection uses it, so its locks always succeed.
int shm_map(sqlite3_file* f, int region, int region_bytes, int extend, void volatile** out) {
  ViewFile* v = reinterpret_cast<ViewFile*>(f);
  if (v->wal_index == nullptr)
    v->wal_index = new std::vector<void*>();
  std::vector<void*>& regions = *v->wal_index;
  *out = nullptr;
  if (static_cast<std::size_t>(region) >= regions.size()) {
    if (!extend)
      return SQLITE_OK;
    regions.resize(static_cast<std::size_t>(region) + 1, nullptr);
  }
  void*& slot = regions[static_cast<std::size_t>(region)];
  if (slot == nullptr) {
    if (!extend)
      return SQLITE_OK;
    slot = sqlite3_malloc(region_bytes);
    if (slot == nullptr)
      return SQLITE_NOMEM;
    std::memset(slot, 0, static_cast<std::size_t>(region_bytes));
  }
  *out = slot;
  return SQLITE_OK;
}
int shm_lock(sqlite3_file*, int, int, int) {
  return SQLITE_OK;
}
void shm_barrier(sqlite3_file*) {
  std::atomic_thread_fence(std::memory_order_seq_cst);
}
int shm_unmap(sqlite3_file* f, int) {
  ViewFile* v = reinterpret_cast<ViewFile*>(f);
  if (v->wal_index != nullptr) {
    for (void* region : *v->wal_index)
      sqlite3_free(region);
    v->wal_index->clear();
  }
  return SQLITE_OK;
}

// Version 2: no xFetch, so SQLite never memory-maps the file.
const sqlite3_io_methods kMethods = {
    2,           file_close, file_read,   file_write,          file_truncate, file_sync,
    file_size,   file_lock,  file_unlock, file_check_reserved, file_control,  file_sector_size,
    file_device, shm_map,    shm_lock,    shm_barrier,         shm_unmap,     nullptr,
    nullptr,
};

int vfs_open(sqlite3_vfs*, const char* name, sqlite3_file* file, int flags, int* out_flags) {
  ViewFile* v = reinterpret_cast<ViewFile*>(file);
  v->base.pMethods = nullptr;
  v->wal_index = nullptr;
  v->read_only = (flags & (SQLITE_OPEN_MAIN_DB | SQLITE_OPEN_WAL | SQLITE_OPEN_MAIN_JOURNAL)) != 0;
  int real_flags = flags;
  if (v->read_only) {
    real_flags &= ~(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_DELETEONCLOSE);
    real_flags |= SQLITE_OPEN_READONLY;
  }
  v->real = static_cast<sqlite3_file*>(sqlite3_malloc(g_real->szOsFile));
  if (v->real == nullptr)
    return SQLITE_NOMEM;
  std::memset(v->real, 0, static_cast<std::size_t>(g_real->szOsFile));
  int got_flags = 0;
  const int rc = g_real->xOpen(g_real, name, v->real, real_flags, &got_flags);
  if (rc != SQLITE_OK) {
    if (v->real->pMethods != nullptr)
      v->real->pMethods->xClose(v->real);
    sqlite3_free(v->real);
    v->real = nullptr;
    return rc;
  }
  if (out_flags != nullptr)
    *out_flags = got_flags;
  v->base.pMethods = &kMethods;
  return SQLITE_OK;
}
int vfs_delete(sqlite3_vfs*, const char*, int) {
  return SQLITE_IOERR_DELETE;  // a view deletes nothing (SQLite's temporary files delete on close)
}
int vfs_access(sqlite3_vfs*, const char* name, int what, int* out) {
  return g_real->xAccess(g_real, name, what, out);
}
int vfs_full_pathname(sqlite3_vfs*, const char* name, int n, char* out) {
  return g_real->xFullPathname(g_real, name, n, out);
}
void* vfs_dlopen(sqlite3_vfs*, const char* name) {
  return g_real->xDlOpen(g_real, name);
}
void vfs_dlerror(sqlite3_vfs*, int n, char* out) {
  g_real->xDlError(g_real, n, out);
}
void (*vfs_dlsym(sqlite3_vfs*, void* handle, const char* symbol))(void) {
  return g_real->xDlSym(g_real, handle, symbol);
}
void vfs_dlclose(sqlite3_vfs*, void* handle) {
  g_real->xDlClose(g_real, handle);
}
int vfs_randomness(sqlite3_vfs*, int n, char* out) {
  return g_real->xRandomness(g_real, n, out);
}
int vfs_sleep(sqlite3_vfs*, int us) {
  return g_real->xSleep(g_real, us);
}
int vfs_current_time(sqlite3_vfs*, double* out) {
  return g_real->xCurrentTime(g_real, out);
}
int vfs_last_error(sqlite3_vfs*, int n, char* out) {
  return g_real->xGetLastError(g_real, n, out);
}
int vfs_current_time64(sqlite3_vfs*, sqlite3_int64* out) {
  return g_real->xCurrentTimeInt64(g_real, out);
}

constexpr const char* kVfsName = "egoreach-private-view";

sqlite3_vfs g_view = {};

}  // namespace

const char* private_view_vfs() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_real = sqlite3_vfs_find(nullptr);
    g_view.iVersion = 2;
    g_view.szOsFile = static_cast<int>(sizeof(ViewFile));
    g_view.mxPathname = g_real->mxPathname;
    g_view.zName = kVfsName;
    g_view.xOpen = vfs_open;
    g_view.xDelete = vfs_delete;
    g_view.xAccess = vfs_access;
    g_view.xFullPathname = vfs_full_pathname;
    g_view.xDlOpen = vfs_dlopen;
    g_view.xDlError = vfs_dlerror;
    g_view.xDlSym = vfs_dlsym;
    g_view.xDlClose = vfs_dlclose;
    g_view.xRandomness = vfs_randomness;
    g_view.xSleep = vfs_sleep;
    g_view.xCurrentTime = vfs_current_time;
    g_view.xGetLastError = vfs_last_error;
    g_view.xCurrentTimeInt64 = vfs_current_time64;
    sqlite3_vfs_register(&g_view, 0);
  });
  return kVfsName;
}

}  // namespace egoreach::db::detail
