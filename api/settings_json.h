// A collection's settings as JSON, {"persistence": 0.07, "chart_metric": "log", ...}: numbers as
// numbers, booleans as booleans, choices as strings (core/pipeline/collection_settings.h).
#pragma once

#include <nlohmann/json.hpp>

#include "core/base/result.h"
#include "core/pipeline/collection_settings.h"

namespace reebdex {

nlohmann::json settings_to_json(const CollectionSettings& settings);
// The members of a "settings" object as setting texts. "invalid_setting" naming the member for
// one that is not an object, an unknown setting, or a value of the wrong JSON type (the value
// itself is checked when the texts are applied).
Result<SettingTexts> settings_from_json(const nlohmann::json& settings);

}  // namespace reebdex
