#include "core/reading/reader_command.h"

#include <charconv>
#include <string_view>
#include <utility>

namespace reebdex {
namespace {

Error refused(const std::string& why) {
  return make_error("invalid_parameter", "reebdex-reader: " + why);
}

template <class T>
bool parse_number(std::string_view text, T& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

std::vector<std::string> reader_arguments(const ReaderCommand& c) {
  std::vector<std::string> words = {"memory_bytes=" + std::to_string(c.memory_bytes),
                                    "cpu_seconds=" + std::to_string(c.cpu_seconds),
                                    "input_bytes=" + std::to_string(c.input_bytes),
                                    "parent=" + std::to_string(c.parent), "task=" + c.task};
  if (c.task == "read") {
    words.push_back("format=" + c.format);
    words.push_back("max_vertices=" + std::to_string(c.max_vertices));
    words.push_back("max_faces=" + std::to_string(c.max_faces));
  } else {
    words.push_back("probe=" + c.probe);
  }
  return words;
}

Result<ReaderCommand> parse_reader_arguments(const std::vector<std::string>& words) {
  using Number = std::uint64_t ReaderCommand::*;
  using Text = std::string ReaderCommand::*;
  static constexpr std::pair<std::string_view, Number> kNumbers[] = {
      {"memory_bytes", &ReaderCommand::memory_bytes}, {"cpu_seconds", &ReaderCommand::cpu_seconds},
      {"input_bytes", &ReaderCommand::input_bytes},   {"parent", &ReaderCommand::parent},
      {"max_vertices", &ReaderCommand::max_vertices}, {"max_faces", &ReaderCommand::max_faces}};
  static constexpr std::pair<std::string_view, Text> kTexts[] = {{"task", &ReaderCommand::task},
                                                                 {"format", &ReaderCommand::format},
                                                                 {"probe", &ReaderCommand::probe}};
  ReaderCommand c;
  for (const std::string& word : words) {
    const std::size_t equals = word.find('=');
    if (equals == std::string::npos) return refused("\"" + word + "\" is not KEY=VALUE");
    const std::string_view key = std::string_view(word).substr(0, equals);
    const std::string_view value = std::string_view(word).substr(equals + 1);
    bool known = false;
    for (const auto& [name, member] : kNumbers)
      if (key == name) {
        if (!parse_number(value, c.*member))
          return refused("\"" + word + "\" does not hold a number");
        known = true;
      }
    for (const auto& [name, member] : kTexts)
      if (key == name) {
        c.*member = value;
        known = true;
      }
    if (!known) return refused("unknown key \"" + std::string(key) + "\"");
  }
  if (c.task == "read" && !c.format.empty()) return c;
  if (c.task == "probe" && !c.probe.empty()) return c;
  return refused("no task (task=read with format=, or task=probe with probe=)");
}

}  // namespace reebdex
