// What may name a collection, an alias or a model, and what a label may be: well-formed UTF-8
// without control characters or characters that disguise text, of bounded length; a name is also
// one segment of a URL path (no '/', not '.' or '..'), since every name is one in the API. The
// one rule for every way a name enters (API, imports, command line): the index's writes check
// it. Anything else (quotes, SQL) is allowed: names only ever reach SQLite as bound parameters.
#pragma once

#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

constexpr std::size_t kMaxNameBytes = 128;
constexpr std::size_t kMaxLabelBytes = 128;

// True for well-formed UTF-8: no overlong forms, surrogates or code points past U+10FFFF.
bool is_utf8(std::string_view text);
// Well-formed UTF-8 without C0 or C1 control characters or DEL, bidirectional controls
// (U+061C, U+200E, U+200F, U+202A..U+202E, U+2066..U+2069), line and paragraph separators
// (U+2028, U+2029), the byte order mark (U+FEFF) or noncharacters (U+FDD0..U+FDEF, U+xFFFE,
// U+xFFFF).
bool is_printable_utf8(std::string_view text);

// "invalid_name" unless 1..kMaxNameBytes bytes of printable UTF-8, without '/', and neither "."
// nor ".."; `what` names the thing in the message ("collection name", "model id").
std::optional<Error> check_name(std::string_view name, std::string_view what);
// Labels may be empty; otherwise printable UTF-8 as names, slashes and dots allowed.
std::optional<Error> check_label(std::string_view label);

// The rule names and labels had before the disguising characters, slashes and dot segments were
// refused (well-formed UTF-8 without control characters, 1..kMaxNameBytes bytes): for what may
// already be stored, so that such a collection or model can still be read, deleted, replaced and
// reindexed; anything new is held to check_name and check_label.
std::optional<Error> check_existing_name(std::string_view name, std::string_view what);
std::optional<Error> check_existing_label(std::string_view label);

}  // namespace reebdex
