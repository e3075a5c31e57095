// JSON as text for every answer and every command's --json output: strings that are not valid
// UTF-8 (a label or a file name as a file gave it) are written with U+FFFD in place of the bad
// bytes, where nlohmann::json's dump() would throw type_error.316 and abort a command.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace reebdex {

// indent < 0: one line; otherwise that many spaces per level.
std::string json_text(const nlohmann::json& j, int indent = -1);

}  // namespace reebdex
