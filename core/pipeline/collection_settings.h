// Every setting that changes a model's charts or the distance between two models: what a
// collection is built with, kept with it in the index (docs/storage.md), and what a query on it
// must be analysed and ranked with. Each setting has a name (the CLI flag with '_' for '-'), a
// kind and a canonical text, so that the index, the JSON API and the command line share one list.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"
#include "core/matching/model_distance.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

struct CollectionSettings {
  AnalysisOptions analysis;  // its deadline is never part of the settings
  ModelDistanceOptions distance;
  // Ranking `auto` (the default): distance.method is fused and distance.rigid_weight is chosen
  // for the collection from its term agreement (core/matching/term_agreement.h) when it ranks;
  // the stored rigid_weight is then unused.
  bool automatic_rigid_weight = true;
  // The version of the signature code the collection's charts were made with. Set by reebdex
  // (at creation, and by a reindex), never by a user.
  int signature_version = kSignatureVersion;
};

enum class SettingKind { real, integer, boolean, choice };

struct SettingSpec {
  std::string_view name;  // as in JSON; the CLI flag is the same with '-' for '_'
  SettingKind kind;
  std::string_view help;  // one line, for `COMMAND --help` and docs
  bool user_settable = true;
  // The value of a setting missing from an index written before the setting existed: what the
  // collection's models were analysed with. Empty: every index has it.
  std::string_view absent_text = {};
};

// All settings, in the order they are listed and stored.
std::span<const SettingSpec> collection_setting_specs();
const SettingSpec* find_setting(std::string_view name);

// Setting values as text, one pair per setting, in the order of collection_setting_specs():
// reals in the shortest text that reads back to the same double, integers in decimal, booleans
// "true"/"false", choices by name.
using SettingTexts = std::vector<std::pair<std::string, std::string>>;
SettingTexts setting_texts(const CollectionSettings& settings);
std::string setting_text(const CollectionSettings& settings, std::string_view name);

// Sets one setting from its text. "invalid_setting" naming the setting for an unknown name, a
// value that does not parse or is out of range, and a setting reebdex keeps for itself set to
// another value than reebdex's own (unless `internal`, for reading stored settings back).
std::optional<Error> set_setting(CollectionSettings& settings, std::string_view name,
                                 std::string_view text, bool internal = false);
// Every pair in order; the first refusal stops. Then "invalid_setting" if the settings contradict
// each other: a method that ranks by the spectrum with no eigenvalues kept.
std::optional<Error> set_settings(CollectionSettings& settings, const SettingTexts& changes,
                                  bool internal = false);

// The names of the settings whose values differ, in spec order.
std::vector<std::string> differing_settings(const CollectionSettings& a,
                                            const CollectionSettings& b);

}  // namespace reebdex
