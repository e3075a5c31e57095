#include "api/settings_json.h"

#include <cmath>

namespace reebdex {

using nlohmann::json;

json settings_to_json(const CollectionSettings& settings) {
  json out = json::object();
  for (const auto& [name, text] : setting_texts(settings)) {
    switch (find_setting(name)->kind) {
      case SettingKind::real:
        out[name] = std::stod(text);
        break;
      case SettingKind::integer:
        out[name] = std::stoll(text);
        break;
      case SettingKind::boolean:
        out[name] = text == "true";
        break;
      case SettingKind::choice:
        out[name] = text;
        break;
    }
  }
  return out;
}

namespace {

Error wrong_type(const std::string& name, const char* expected) {
  return make_error("invalid_setting", "settings." + name + " must be " + expected);
}

// The text of one member's value, as the CLI would give it.
Result<std::string> value_text(const std::string& name, SettingKind kind, const json& value) {
  switch (kind) {
    case SettingKind::real:
      if (!value.is_number()) return wrong_type(name, "a number");
      return value.dump();
    case SettingKind::integer:
      if (value.is_number_integer()) return value.dump();
      if (value.is_number_float() && std::isfinite(value.get<double>()) &&
          value.get<double>() == std::floor(value.get<double>()) &&
          std::fabs(value.get<double>()) < 1e15)
        return std::to_string((long long)value.get<double>());
      return wrong_type(name, "an integer");
    case SettingKind::boolean:
      if (!value.is_boolean()) return wrong_type(name, "true or false");
      return std::string(value.get<bool>() ? "true" : "false");
    case SettingKind::choice:
      if (!value.is_string()) return wrong_type(name, "a string");
      return value.get<std::string>();
  }
  return wrong_type(name, "a value");
}

}  // namespace

Result<SettingTexts> settings_from_json(const json& settings) {
  if (!settings.is_object())
    return make_error("invalid_setting", "\"settings\" must be an object of setting: value");
  SettingTexts texts;
  for (const auto& [name, value] : settings.items()) {
    const SettingSpec* spec = find_setting(name);
    if (!spec) {
      // The core's message lists the settings there are.
      CollectionSettings scratch;
      return *set_setting(scratch, name, "");
    }
    Result<std::string> text = value_text(name, spec->kind, value);
    if (!text) return text.error();
    texts.emplace_back(name, std::move(*text));
  }
  return texts;
}

}  // namespace reebdex
