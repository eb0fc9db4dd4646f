// A database location on a command line: a file path, or a PostgreSQL server's address
// read into its connection fields and written back the same; an address with a password,
// without a database or with a bad port is refused with a message naming it.
#include <QtTest>

#include "egoreach/db/database_location.h"

using namespace egoreach::db;

class TestDatabaseLocation : public QObject {
  Q_OBJECT
 private slots:
  void a_path_is_an_sqlite_file();
  void a_server_address_is_read_into_its_fields_data();
  void a_server_address_is_read_into_its_fields();
  void bad_addresses_are_refused_data();
  void bad_addresses_are_refused();
};

void TestDatabaseLocation::a_path_is_an_sqlite_file() {
  for (const std::string path : {"/tmp/clinic.sqlite", "clinic.sqlite", "postgresql.sqlite"}) {
    auto l = DatabaseLocation::from_argument(path);
    QVERIFY(l.ok());
    QCOMPARE(l.value().backend, Backend::kSqlite);
    QCOMPARE(l.value().sqlite_path, path);
    QCOMPARE(l.value().argument(), path);
  }
}

void TestDatabaseLocation::a_server_address_is_read_into_its_fields_data() {
  QTest::addColumn<QString>("address");
  QTest::addColumn<QString>("host");
  QTest::addColumn<int>("port");
  QTest::addColumn<QString>("user");
  QTest::addColumn<QString>("dbname");
  QTest::addColumn<QString>("written");
  QTest::newRow("full") << "postgresql://ther@db.clinic.local:6543/egoreach"
                        << "db.clinic.local" << 6543 << "ther"
                        << "egoreach"
                        << "postgresql://ther@db.clinic.local:6543/egoreach";
  QTest::newRow("default port") << "postgres://u@10.0.0.2/clinic"
                                << "10.0.0.2" << 5432 << "u"
                                << "clinic"
                                << "postgresql://u@10.0.0.2:5432/clinic";
  QTest::newRow("no user") << "postgresql://h:1/d"
                           << "h" << 1 << ""
                           << "d"
                           << "postgresql://@h:1/d";
  QTest::newRow("highest port") << "postgresql://a@h:65535/d"
                                << "h" << 65535 << "a"
                                << "d"
                                << "postgresql://a@h:65535/d";
}

void TestDatabaseLocation::a_server_address_is_read_into_its_fields() {
  QFETCH(QString, address);
  QFETCH(QString, host);
  QFETCH(int, port);
  QFETCH(QString, user);
  QFETCH(QString, dbname);
  QFETCH(QString, written);
  auto l = DatabaseLocation::from_argument(address.toStdString());
  QVERIFY2(l.ok(), l.ok() ? "" : l.error().c_str());
  QCOMPARE(l.value().backend, Backend::kPostgres);
  auto info = parse_pg_conninfo(l.value().pg_conninfo);
  QVERIFY(info.ok());
  QCOMPARE(QString::fromStdString(info.value().host), host);
  QCOMPARE(info.value().port, port);
  QCOMPARE(QString::fromStdString(info.value().user), user);
  QCOMPARE(QString::fromStdString(info.value().dbname), dbname);
  QVERIFY(info.value().password.empty());
  QCOMPARE(QString::fromStdString(l.value().argument()), written);
  // What a game process is given reads back to the same server.
  auto again = DatabaseLocation::from_argument(l.value().argument());
  QVERIFY(again.ok());
  QCOMPARE(again.value().pg_conninfo, l.value().pg_conninfo);
}

void TestDatabaseLocation::bad_addresses_are_refused_data() {
  QTest::addColumn<QString>("address");
  QTest::addColumn<QString>("reason");
  QTest::newRow("password") << "postgresql://u:secret@h:5432/d"
                            << "password";
  QTest::newRow("no database") << "postgresql://u@h:5432/"
                               << "no database name";
  QTest::newRow("no slash") << "postgresql://u@h:5432"
                            << "no database name";
  QTest::newRow("port 0") << "postgresql://u@h:0/d"
                          << "port '0'";
  QTest::newRow("port 65536") << "postgresql://u@h:65536/d"
                              << "port '65536'";
  QTest::newRow("port text") << "postgresql://u@h:x1/d"
                             << "port 'x1'";
  QTest::newRow("empty port") << "postgresql://u@h:/d"
                              << "port ''";
  QTest::newRow("no host") << "postgresql://u@:5432/d"
                           << "no host";
  QTest::newRow("space in name") << "postgresql://u@h:5432/my db"
                                 << "'my db'";
  QTest::newRow("semicolon") << "postgresql://u;x@h:5432/d"
                             << "'u;x'";
}

void TestDatabaseLocation::bad_addresses_are_refused() {
  QFETCH(QString, address);
  QFETCH(QString, reason);
  auto l = DatabaseLocation::from_argument(address.toStdString());
  QVERIFY(!l.ok());
  QVERIFY2(l.error().find(reason.toStdString()) != std::string::npos, l.error().c_str());
  if (address.contains(QStringLiteral("secret")))
    QVERIFY2(l.error().find("secret") == std::string::npos, l.error().c_str());
  else
    QVERIFY2(l.error().find("--db " + address.toStdString()) != std::string::npos,
             l.error().c_str());
}

QTEST_GUILESS_MAIN(TestDatabaseLocation)
#include "test_database_location.moc"
