#pragma once
// A minimal JSON object writer for the command-line summaries (one flat or nested object,
// keys in insertion order). Numbers are written with enough digits to round-trip.

#include <string>
#include <string_view>

namespace egoreach::cli {

class JsonWriter {
 public:
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& begin_array(std::string_view key);
  JsonWriter& end_array();
  JsonWriter& field(std::string_view key, std::string_view value);
  JsonWriter& field(std::string_view key, const char* value) {
    return field(key, std::string_view(value));
  }
  JsonWriter& field(std::string_view key, double value);
  JsonWriter& field(std::string_view key, int value);
  JsonWriter& field(std::string_view key, bool value);
  JsonWriter& element(std::string_view value);  // a string inside an array
  const std::string& str() const { return text_; }

 private:
  void separator();
  void key(std::string_view key);
  std::string text_;
  bool first_ = true;
};

std::string json_escape(std::string_view text);

}  // namespace egoreach::cli
