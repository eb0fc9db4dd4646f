#include "egoreach/db/principal.h"

#include <cstdlib>

namespace egoreach::db {

std::string_view role_name(Role role) {
  switch (role) {
    case Role::kAdministrator:
      return "administrator";
    case Role::kTherapist:
      return "therapist";
    case Role::kPatientKiosk:
      return "patient_kiosk";
  }
  return "unknown";
}

Result<Role> parse_role(std::string_view name) {
  if (name == "administrator")
    return Role::kAdministrator;
  if (name == "therapist")
    return Role::kTherapist;
  if (name == "patient_kiosk")
    return Role::kPatientKiosk;
  return make_error("unknown role '" + std::string(name) +
                    "' (expected administrator, therapist or patient_kiosk)");
}

Principal Principal::local_operator() {
  Principal p;
  p.user_id = 0;
  const char* login = std::getenv("USER");
  p.username = std::string("local:") + (login != nullptr && *login != '\0' ? login : "operator");
  p.role = Role::kAdministrator;
  return p;
}

std::string Principal::describe() const {
  return std::string(role_name(role)) + " '" + username + "'";
}

Status require_staff(const Principal& who, std::string_view action) {
  if (who.is_staff())
    return {};
  return make_error("permission denied: " + who.describe() + " may not " + std::string(action) +
                    " (therapists and administrators only)");
}

Status require_administrator(const Principal& who, std::string_view action) {
  if (who.role == Role::kAdministrator)
    return {};
  return make_error("permission denied: " + who.describe() + " may not " + std::string(action) +
                    " (administrators only)");
}

Status require_patient_access(const Principal& who, std::int64_t patient_id,
                              std::string_view action) {
  if (who.is_staff())
    return {};
  if (who.patient_id && *who.patient_id == patient_id)
    return {};
  return make_error("permission denied: " + who.describe() + " may not " + std::string(action) +
                    " of patient " + std::to_string(patient_id) +
                    " (a kiosk reaches only its own patient)");
}

}  // namespace egoreach::db
