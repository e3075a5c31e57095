#include "core/reading/collada_references.h"

#include <string>

namespace reebdex {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::size_t skip_spaces(std::string_view text, std::size_t at) {
  while (at < text.size() && is_space(text[at])) ++at;
  return at;
}

// The value of the attribute whose name ends at `end` (an '=' and a quote after optional
// spaces), or none if no value follows.
std::optional<std::string_view> attribute_value(std::string_view text, std::size_t end) {
  std::size_t at = skip_spaces(text, end);
  if (at >= text.size() || text[at] != '=') return std::nullopt;
  at = skip_spaces(text, at + 1);
  if (at >= text.size() || (text[at] != '"' && text[at] != '\'')) return std::nullopt;
  const std::size_t close = text.find(text[at], at + 1);
  if (close == std::string_view::npos) return text.substr(at + 1);
  return text.substr(at + 1, close - at - 1);
}

}  // namespace

std::optional<Error> refuse_collada_external_references(std::string_view dae) {
  for (const std::string_view name : {std::string_view("url"), std::string_view("source")}) {
    for (std::size_t at = dae.find(name); at != std::string_view::npos;
         at = dae.find(name, at + 1)) {
      if (at == 0 || !is_space(dae[at - 1])) continue;  // part of another name
      const std::optional<std::string_view> value = attribute_value(dae, at + name.size());
      if (!value || (!value->empty() && (*value)[0] == '#')) continue;
      return make_error("mesh_external_reference",
                        "the Collada file's " + std::string(name) + "=\"" +
                            std::string(value->substr(0, 200)) +
                            "\" names another document: only references inside the file "
                            "(\"#id\") are read; merge the documents into one file");
    }
  }
  return std::nullopt;
}

}  // namespace reebdex
