// The collection settings (core/pipeline/collection_settings.h) on the command line, all from
// their one table: --NAME (the setting's name with '-' for '_') for every user-settable setting,
// with its help and default; a boolean setting as a switch with its negation (--normalise and
// --no-normalise, --area-weight and --no-area-weight, --split-disks=false).
#pragma once

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string>
#include <string_view>

#include "core/pipeline/collection_settings.h"

namespace reebdex {

// "feature_radius" -> "--feature-radius".
std::string setting_flag(std::string_view name);

// Adds the flag of every user-settable setting not in `except`. Each one given is checked by
// set_setting (a refusal names the flag) and lands in `given` as (name, canonical text), once
// per setting, the last one given winning; once parsed, all of them are checked together by
// set_settings (a ranking by the spectrum with --eigenvalues 0 is a usage error).
void add_setting_flags(CLI::App& app, SettingTexts& given,
                       std::initializer_list<std::string_view> except = {});

// The same flags, left out of --help, each refused with `reason` (NAME in it replaced by the
// setting's name): for a command whose settings come from elsewhere, so that a setting given to
// it is not silently ignored.
void refuse_setting_flags(CLI::App& app, const std::string& reason);

// --set KEY=VALUE, repeatable, KEY a setting's name with '_' or '-'; checked and collected as by
// add_setting_flags (a refusal names the key).
void add_setting_assignments(CLI::App& app, SettingTexts& given);

// The default settings with `given` applied (each was checked when it was collected).
CollectionSettings settings_with(const SettingTexts& given);

}  // namespace reebdex
