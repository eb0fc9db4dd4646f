// Accounts: Argon2id hashes (never the password, in the tables or anywhere in the file),
// authentication, lockout after repeated failures and its expiry, administrators only.
#include <QtTest>

#include <QSqlQuery>

#include "db_test_support.h"
#include "egoreach/db/accounts.h"
#include "egoreach/db/audit_log.h"
#include "egoreach/db/patients.h"

using namespace egoreach;
using namespace egoreach::db;
using namespace egoreach::db::testing;

class TestAccounts : public QObject {
  Q_OBJECT
 private slots:
  void hash_is_argon2id_and_verifies();
  void password_never_stored_in_clear();
  void authenticate_gives_the_principal();
  void lockout_after_repeated_failures_then_expiry();
  void administrator_unlocks();
  void only_administrators_manage_accounts();
  void bad_accounts_are_refused_naming_the_field();
};

namespace {
const PasswordCost kFast = PasswordCost::minimal();
constexpr const char* kSecret = "correct horse battery staple";
}  // namespace

void TestAccounts::hash_is_argon2id_and_verifies() {
  auto h = hash_password(kSecret, kFast);
  QVERIFY(h.ok());
  QVERIFY2(h.value().rfind("$argon2id$", 0) == 0, h.value().c_str());
  QVERIFY(verify_password(h.value(), kSecret));
  QVERIFY(!verify_password(h.value(), "correct horse battery stapl"));
  // Salted: the same password hashes differently each time.
  auto h2 = hash_password(kSecret, kFast);
  QVERIFY(h2.ok());
  QVERIFY(h.value() != h2.value());
  QVERIFY(verify_password(h2.value(), kSecret));
  // The production cost is libsodium's INTERACTIVE one (2 passes, 64 MiB).
  QCOMPARE(PasswordCost::interactive().ops_limit, 2ULL);
  QCOMPARE(PasswordCost::interactive().mem_limit_bytes, std::size_t{64} << 20);
}

void TestAccounts::password_never_stored_in_clear() {
  ScratchDatabase scratch(Backend::kSqlite);
  {
    auto db = Database::open(scratch.location());
    QVERIFY(db.ok());
    AccountRepository accounts(db.value(), kFast);
    QVERIFY(accounts
                .create(Principal::local_operator(),
                        {"alice", "Alice", Role::kTherapist, kSecret, std::nullopt})
                .ok());
    QVERIFY(!accounts.authenticate("alice", "wrong password 1").ok());
    QSqlQuery q(db.value().connection());
    QVERIFY(q.exec(QStringLiteral("SELECT password_hash FROM users WHERE username = 'alice'")));
    QVERIFY(q.next());
    QVERIFY(q.value(0).toString().startsWith(QStringLiteral("$argon2id$")));
    QVERIFY(!q.value(0).toString().contains(QString::fromUtf8(kSecret)));
    // Neither password appears in the audit log.
    auto log = AuditLog(db.value()).list(Principal::local_operator());
    QVERIFY(log.ok());
    QVERIFY(!log.value().empty());
    for (const AuditEntry& e : log.value()) {
      QVERIFY(e.details.find(kSecret) == std::string::npos);
      QVERIFY(e.details.find("wrong password") == std::string::npos);
    }
  }
  // Nor anywhere in the file or its WAL.
  const std::string bytes = read_file(scratch.location().sqlite_path) +
                            read_file(scratch.location().sqlite_path + "-wal");
  QVERIFY(!bytes.empty());
  QVERIFY(bytes.find(kSecret) == std::string::npos);
  QVERIFY(bytes.find("wrong password 1") == std::string::npos);
}

void TestAccounts::authenticate_gives_the_principal() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  const Principal op = Principal::local_operator();
  auto patient = PatientRepository(db.value()).create(op, patient_named("P1"));
  QVERIFY(patient.ok());
  AccountRepository accounts(db.value(), kFast);
  auto id = accounts.create(op, {"kiosk1", "Kiosk", Role::kPatientKiosk, kSecret, patient.value()});
  QVERIFY2(id.ok(), id.ok() ? "" : id.error().c_str());
  auto who = accounts.authenticate("kiosk1", kSecret);
  QVERIFY2(who.ok(), who.ok() ? "" : who.error().c_str());
  QCOMPARE(who.value().user_id, id.value());
  QCOMPARE(who.value().role, Role::kPatientKiosk);
  QCOMPARE(who.value().patient_id.value(), patient.value());
  auto unknown = accounts.authenticate("nobody", kSecret);
  auto wrong = accounts.authenticate("kiosk1", "not the password");
  QVERIFY(!unknown.ok() && !wrong.ok());
  // The same words for both, so usernames cannot be probed.
  QVERIFY(unknown.error().find("wrong username or password") != std::string::npos);
  QVERIFY(wrong.error().find("wrong username or password") != std::string::npos);
}

void TestAccounts::lockout_after_repeated_failures_then_expiry() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  AccountRepository accounts(db.value(), kFast);
  QVERIFY(accounts
              .create(Principal::local_operator(),
                      {"bob", "Bob", Role::kTherapist, kSecret, std::nullopt})
              .ok());
  const std::int64_t t0 = 1'700'000'000'000;
  for (int i = 1; i < kMaxFailedLogins; ++i) {
    auto r = accounts.authenticate("bob", "bad password", t0 + i);
    QVERIFY(!r.ok());
    QVERIFY(r.error().find("locked") == std::string::npos);
  }
  auto fifth = accounts.authenticate("bob", "bad password", t0 + 10);
  QVERIFY(!fifth.ok());
  QVERIFY2(fifth.error().find("locked") != std::string::npos, fifth.error().c_str());
  // Locked: even the right password is refused until the lockout ends.
  auto during = accounts.authenticate("bob", kSecret, t0 + 10 + kLockoutMs - 1);
  QVERIFY(!during.ok());
  QVERIFY2(during.error().find("locked") != std::string::npos, during.error().c_str());
  auto after = accounts.authenticate("bob", kSecret, t0 + 10 + kLockoutMs + 1);
  QVERIFY2(after.ok(), after.ok() ? "" : after.error().c_str());
  // A success resets the count: four more failures do not lock.
  for (int i = 1; i < kMaxFailedLogins; ++i) {
    QVERIFY(!accounts.authenticate("bob", "bad password", t0 + kLockoutMs + 100 + i).ok());
  }
  QVERIFY(accounts.authenticate("bob", kSecret, t0 + kLockoutMs + 200).ok());
}

void TestAccounts::administrator_unlocks() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  AccountRepository accounts(db.value(), kFast);
  const Principal op = Principal::local_operator();
  QVERIFY(accounts.create(op, {"carol", "Carol", Role::kTherapist, kSecret, std::nullopt}).ok());
  for (int i = 0; i < kMaxFailedLogins; ++i)
    QVERIFY(!accounts.authenticate("carol", "bad password").ok());
  QVERIFY(!accounts.authenticate("carol", kSecret).ok());
  QVERIFY(!accounts.unlock(therapist(), "carol").ok());
  QVERIFY(accounts.unlock(op, "carol").ok());
  QVERIFY(accounts.authenticate("carol", kSecret).ok());
  QVERIFY(!accounts.unlock(op, "nobody").ok());
}

void TestAccounts::only_administrators_manage_accounts() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  AccountRepository accounts(db.value(), kFast);
  auto r =
      accounts.create(therapist(), {"eve", "Eve", Role::kAdministrator, kSecret, std::nullopt});
  QVERIFY(!r.ok());
  QVERIFY2(r.error().find("permission denied") != std::string::npos, r.error().c_str());
  QVERIFY(!accounts.list(therapist()).ok());
  QVERIFY(!accounts.list(kiosk(1)).ok());
  QVERIFY(accounts.list(Principal::local_operator()).ok());
  QVERIFY(accounts.list(Principal::local_operator()).value().empty());
}

void TestAccounts::bad_accounts_are_refused_naming_the_field() {
  ScratchDatabase scratch(Backend::kSqlite);
  auto db = Database::open(scratch.location());
  QVERIFY(db.ok());
  AccountRepository accounts(db.value(), kFast);
  const Principal op = Principal::local_operator();
  auto short_pw = accounts.create(op, {"dan", "Dan", Role::kTherapist, "short", std::nullopt});
  QVERIFY(!short_pw.ok());
  QVERIFY(short_pw.error().find("password") != std::string::npos);
  auto kiosk_without_patient =
      accounts.create(op, {"k", "K", Role::kPatientKiosk, kSecret, std::nullopt});
  QVERIFY(!kiosk_without_patient.ok());
  QVERIFY(kiosk_without_patient.error().find("patient") != std::string::npos);
  QVERIFY(accounts.create(op, {"dan", "Dan", Role::kTherapist, kSecret, std::nullopt}).ok());
  auto dup = accounts.create(op, {"dan", "Dan 2", Role::kTherapist, kSecret, std::nullopt});
  QVERIFY(!dup.ok());
  QVERIFY2(dup.error().find("already taken") != std::string::npos, dup.error().c_str());
  auto bad_name = accounts.create(op, {"dan smith", "D", Role::kTherapist, kSecret, std::nullopt});
  QVERIFY(!bad_name.ok());
  QVERIFY(bad_name.error().find("username") != std::string::npos);
}

QTEST_GUILESS_MAIN(TestAccounts)
#include "test_accounts.moc"
