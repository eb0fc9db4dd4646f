#pragma once
// Principal: the acting user of every repository call. Roles are enforced here, in the
// data layer, so that a screen that forgets to hide a button still cannot leak or change
// data (SPEC section 7).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "egoreach/core/result.h"

namespace egoreach::db {

enum class Role {
  kAdministrator,  // accounts, every patient, maintenance
  kTherapist,      // patients, prescriptions, sessions, assessments
  kPatientKiosk,   // one patient: start what was prescribed, answer questionnaires
};

std::string_view role_name(Role role);  // "administrator", "therapist", "patient_kiosk"
Result<Role> parse_role(std::string_view name);

struct Principal {
  std::int64_t user_id = 0;  // 0 for the local operator (no account row)
  std::string username;
  Role role = Role::kPatientKiosk;
  std::optional<std::int64_t> patient_id;  // the kiosk's own patient; empty for staff

  // The owner of the database file running a maintenance or batch command
  // (egoreach-cli): file permissions already give them everything, so they act as an
  // administrator, recorded in the audit log as "local:<login>".
  static Principal local_operator();

  bool is_staff() const { return role != Role::kPatientKiosk; }
  // Name for the audit log and error messages: "therapist 'alice'".
  std::string describe() const;
};

// The role checks. `action` names what was refused, e.g. "create a prescription".
Status require_staff(const Principal& who, std::string_view action);
Status require_administrator(const Principal& who, std::string_view action);
// Staff may reach every patient; a kiosk only its own.
Status require_patient_access(const Principal& who, std::int64_t patient_id,
                              std::string_view action);

}  // namespace egoreach::db
