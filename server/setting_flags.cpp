#include "server/setting_flags.h"

#include <algorithm>

namespace reebdex {
namespace {

const char* type_name(SettingKind kind) {
  switch (kind) {
    case SettingKind::real:
      return "F";
    case SettingKind::integer:
      return "N";
    case SettingKind::boolean:
      return "";
    case SettingKind::choice:
      return "NAME";
  }
  return "";
}

// Replaces the setting's earlier value, so that `given` holds each setting once.
void record(SettingTexts& given, const std::string& name, const std::string& text) {
  auto at =
      std::find_if(given.begin(), given.end(), [&](const auto& p) { return p.first == name; });
  if (at == given.end())
    given.emplace_back(name, text);
  else
    at->second = text;
}

// Checks `text` with set_setting and, when it is accepted, records its canonical text.
std::optional<Error> take_setting(SettingTexts& given, const std::string& name,
                                  const std::string& text) {
  CollectionSettings scratch;
  if (auto refused = set_setting(scratch, name, text)) return refused;
  record(given, name, setting_text(scratch, name));
  return std::nullopt;
}

// set_setting's refusal, worded for a flag CLI11 names itself: "must be a number ..., not 'x'".
std::string flag_refusal(std::string_view name, const std::string& message) {
  const std::string prefix = std::string(name) + " is ";
  return message.rfind(prefix, 0) == 0 ? "must be " + message.substr(prefix.size()) : message;
}

// The switch and its negation of a boolean setting, or the flag that takes a value.
CLI::Option* add_flag_shape(CLI::App& app, const SettingSpec& spec) {
  const std::string flag = setting_flag(spec.name);
  if (spec.kind == SettingKind::boolean) return app.add_flag(flag + ",!--no-" + flag.substr(2));
  return app.add_option(flag)->type_name(type_name(spec.kind));
}

}  // namespace

std::string setting_flag(std::string_view name) {
  std::string flag = "--" + std::string(name);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void add_setting_flags(CLI::App& app, SettingTexts& given,
                       std::initializer_list<std::string_view> except) {
  const CollectionSettings defaults;
  for (const SettingSpec& spec : collection_setting_specs()) {
    if (!spec.user_settable || std::find(except.begin(), except.end(), spec.name) != except.end())
      continue;
    const std::string name(spec.name), value = setting_text(defaults, name);
    CLI::Option* option = add_flag_shape(app, spec)->group("Settings");
    // A switch shows no value in CLI11's help, so its default goes into the description.
    option->description(spec.kind == SettingKind::boolean
                            ? std::string(spec.help) + " (default " + value + ")"
                            : std::string(spec.help));
    if (spec.kind != SettingKind::boolean) option->default_str(value);
    option->check(CLI::Validator(
        [&given, name](std::string& text) {
          const auto refused = take_setting(given, name, text);
          return refused ? flag_refusal(name, refused->message) : std::string();
        },
        ""));
  }
  // Each flag was checked alone; together they must not contradict each other (a spectral
  // ranking with no eigenvalues kept), or they would become defaults every collection refuses.
  app.parse_complete_callback([&given] {
    CollectionSettings settings;
    if (auto refused = set_settings(settings, given))
      throw CLI::ValidationError("settings", refused->message);
  });
}

void refuse_setting_flags(CLI::App& app, const std::string& reason) {
  for (const SettingSpec& spec : collection_setting_specs()) {
    if (!spec.user_settable) continue;
    // CLI11 leaves a hidden option's name out of its refusal: the message names the flag.
    std::string message = setting_flag(spec.name) + ": " + reason;
    for (std::size_t at; (at = message.find("NAME")) != std::string::npos;)
      message.replace(at, 4, spec.name);
    add_flag_shape(app, spec)->group("")->check(
        CLI::Validator([message](std::string&) { return message; }, ""));
  }
}

void add_setting_assignments(CLI::App& app, SettingTexts& given) {
  std::string names;
  for (const SettingSpec& spec : collection_setting_specs())
    if (spec.user_settable) names += (names.empty() ? "" : ", ") + std::string(spec.name);
  app.add_option("--set")
      ->description("set a setting, e.g. --set persistence=0.1; repeatable; settings: " + names)
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->check(CLI::Validator(
          [&given](std::string& text) {
            const std::size_t equals = text.find('=');
            if (equals == std::string::npos || equals == 0)
              return "must be KEY=VALUE (e.g. persistence=0.1), not '" + text.substr(0, 64) + "'";
            std::string name = text.substr(0, equals);
            std::replace(name.begin(), name.end(), '-', '_');
            const auto refused = take_setting(given, name, text.substr(equals + 1));
            return refused ? refused->message : std::string();
          },
          ""));
}

CollectionSettings settings_with(const SettingTexts& given) {
  CollectionSettings settings;
  // Cannot refuse: each text was set_setting's own, and add_setting_flags checked them together.
  set_settings(settings, given);
  return settings;
}

}  // namespace reebdex
