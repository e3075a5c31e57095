// The nesting depth of JSON text, found by a scan that allocates nothing: what is checked before
// any JSON parser sees a request's or a file's JSON, since parsers (nlohmann::json's DOM, its
// dump, rapidjson in Assimp) use memory or stack for every level, and a few megabytes of '['
// would otherwise cost hundreds of megabytes or the thread's stack.
#pragma once

#include <string_view>

namespace reebdex {

// The deepest nesting of arrays and objects in JSON text (brackets inside strings not counted).
// Text that is not JSON gets a number too: the parser that follows refuses it.
int json_nesting_depth(std::string_view text);

}  // namespace reebdex
