#include "egoreach/db/fhir_questionnaire.h"

#include <set>

#include <QJsonArray>

namespace egoreach::db {

namespace {

QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

QJsonObject integer_extension(const char* name, int value) {
  return QJsonObject{
      {"url", QStringLiteral("http://hl7.org/fhir/StructureDefinition/") + QLatin1String(name)},
      {"valueInteger", value}};
}

// "1 = Strongly disagree, 5 = Strongly agree" for the anchors of `prefix` ("anchor." or
// "<item>.anchor.") over [min, max]; empty when there are none.
std::string anchors(const instruments::Instrument& in, const std::string& language,
                    const std::string& prefix, int min, int max) {
  std::string out;
  for (int v = min; v <= max; ++v) {
    const std::string key = prefix + std::to_string(v);
    const std::string text = in.text(language, key);
    if (text != key)
      out += (out.empty() ? "" : ", ") + std::to_string(v) + " = " + text;
  }
  return out;
}

}  // namespace

std::string questionnaire_canonical(const std::string& instrument, const std::string& version) {
  return kQuestionnaireUrlPrefix + instrument + (version.empty() ? "" : "|" + version);
}

QJsonObject fhir_questionnaire(const instruments::Instrument& in, const std::string& language) {
  std::set<std::string> credited;
  for (const instruments::CreditRule& rule : in.credits)
    credited.insert(rule.items.begin(), rule.items.end());
  QJsonArray items;
  if (!in.items.empty() && in.scale_text() != "mixed") {
    const std::string scale =
        anchors(in, language, "anchor.", in.items.front().min, in.items.front().max);
    if (!scale.empty()) {
      items.append(QJsonObject{{"linkId", "scale"}, {"type", "display"}, {"text", qs(scale)}});
    }
  }
  for (const instruments::Item& item : in.items) {
    std::string text = in.text(language, item.id);
    if (const std::string own = anchors(in, language, item.id + ".anchor.", item.min, item.max);
        !own.empty()) {
      text += " (" + own + ")";
    }
    items.append(QJsonObject{{"linkId", qs(item.id)},
                             {"text", qs(text)},
                             {"type", "integer"},
                             {"required", credited.count(item.id) == 0},
                             {"extension", QJsonArray{integer_extension("minValue", item.min),
                                                      integer_extension("maxValue", item.max)}}});
  }
  std::string description = in.citation;
  description +=
      in.official_wording ? " Official wording." : " Item texts in EgoReach's own words.";
  for (const std::string& fact : in.unconfirmed)
    description += " Unconfirmed: " + fact + ".";
  return QJsonObject{{"resourceType", "Questionnaire"},
                     {"url", qs(kQuestionnaireUrlPrefix + in.id)},
                     {"version", qs(in.version)},
                     {"name", qs(in.id)},
                     {"title", qs(in.text(language, "title"))},
                     {"status", "active"},
                     {"subjectType", QJsonArray{"Patient"}},
                     {"publisher", "EgoReach"},
                     {"description", qs(description)},
                     {"copyright", qs(in.licence)},
                     {"item", items}};
}

}  // namespace egoreach::db
