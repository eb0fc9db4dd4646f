// libpq's password file: an entry is added with its ':' and '\' escaped as libpq reads
// them, an entry for the same server replaced, every other line kept byte for byte, and
// the file left readable by its owner only (libpq ignores it otherwise), even when it was
// not before; a password that cannot be kept is refused without writing or echoing it.
#include <QtTest>

#include <fstream>

#include <sys/stat.h>

#include "db_test_support.h"
#include "egoreach/db/pg_password_file.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestPgPasswordFile : public QObject {
  Q_OBJECT
 private slots:
  void entries_are_added_replaced_and_others_kept();
  void the_file_is_readable_by_its_owner_only();
  void the_path_follows_pgpassfile_then_home();
  void a_password_with_a_line_break_is_refused();
};

namespace {

PgConnectionInfo server(const std::string& host, int port, const std::string& db,
                        const std::string& user) {
  PgConnectionInfo info;
  info.host = host;
  info.port = port;
  info.dbname = db;
  info.user = user;
  return info;
}

unsigned mode_of(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0xFFFF;
}

}  // namespace

void TestPgPasswordFile::entries_are_added_replaced_and_others_kept() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("pgpass")).toStdString();
  const std::string others =
      "# the clinic's other servers\n*:*:*:backup:b4ckup\nother:5432:x:y:z\n";
  std::ofstream(path) << others;
  QVERIFY(remember_pg_password(path, server("db.local", 6543, "ego", "ther"), "one").ok());
  QCOMPARE(read_file(path), others + "db.local:6543:ego:ther:one\n");
  // Another server, then the first one's new password: the old line goes, the rest stays.
  QVERIFY(remember_pg_password(path, server("db.local", 6543, "ego2", "ther"), "two").ok());
  QVERIFY(remember_pg_password(path, server("db.local", 6543, "ego", "ther"), "thr:ee\\").ok());
  QCOMPARE(read_file(path),
           others + "db.local:6543:ego2:ther:two\n" + "db.local:6543:ego:ther:thr\\:ee\\\\\n");
  // A field holding ':' is escaped, and matched escaped.
  QVERIFY(remember_pg_password(path, server("fe80::1", 5432, "d", "u"), "p").ok());
  QVERIFY(remember_pg_password(path, server("fe80::1", 5432, "d", "u"), "q").ok());
  const std::string text = read_file(path);
  QVERIFY(text.find("fe80\\:\\:1:5432:d:u:q\n") != std::string::npos);
  QVERIFY(text.find(":p\n") == std::string::npos);
}

void TestPgPasswordFile::the_file_is_readable_by_its_owner_only() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("new")).toStdString();
  QVERIFY(remember_pg_password(path, server("h", 1, "d", "u"), "p").ok());
  QCOMPARE(mode_of(path), 0600u);
  const std::string loose = dir.filePath(QStringLiteral("loose")).toStdString();
  std::ofstream(loose) << "a:1:b:c:d\n";
  ::chmod(loose.c_str(), 0644);
  QVERIFY(remember_pg_password(loose, server("h", 1, "d", "u"), "p").ok());
  QCOMPARE(mode_of(loose), 0600u);
  QCOMPARE(read_file(loose), std::string("a:1:b:c:d\nh:1:d:u:p\n"));
}

void TestPgPasswordFile::the_path_follows_pgpassfile_then_home() {
  const QByteArray saved_file = qgetenv("PGPASSFILE"), saved_home = qgetenv("HOME");
  qputenv("PGPASSFILE", "/somewhere/pass");
  QCOMPARE(pg_password_file_path(), std::string("/somewhere/pass"));
  qunsetenv("PGPASSFILE");
  qputenv("HOME", "/home/x");
  QCOMPARE(pg_password_file_path(), std::string("/home/x/.pgpass"));
  qunsetenv("HOME");
  QCOMPARE(pg_password_file_path(), std::string());
  QVERIFY(!remember_pg_password("", server("h", 1, "d", "u"), "p").ok());
  if (!saved_file.isNull())
    qputenv("PGPASSFILE", saved_file);
  qputenv("HOME", saved_home);
}

void TestPgPasswordFile::a_password_with_a_line_break_is_refused() {
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("pgpass")).toStdString();
  std::ofstream(path) << "a:1:b:c:d\n";
  auto s = remember_pg_password(path, server("h", 1, "d", "u"), "p\nq");
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find(path) != std::string::npos, s.error().c_str());
  QVERIFY(s.error().find("p\nq") == std::string::npos);
  QCOMPARE(read_file(path), std::string("a:1:b:c:d\n"));
}

QTEST_GUILESS_MAIN(TestPgPasswordFile)
#include "test_pg_password_file.moc"
