#include "server/command_app.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <vector>

namespace reebdex {
namespace {

// Edits between two flag names, to suggest the flag meant by a misspelt one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool is_flag(const std::string& arg) {
  if (arg.size() < 2 || arg[0] != '-') return false;
  double number = 0;
  const auto [end, ec] = std::from_chars(arg.data(), arg.data() + arg.size(), number);
  return !(ec == std::errc() && end == arg.data() + arg.size());  // "-1" is a value
}

// "unknown flag --persistance (did you mean --persistence?)", or the first stray argument.
std::string unexpected_arguments(const CLI::App& app, const std::vector<std::string>& extras) {
  for (const std::string& arg : extras) {
    if (!is_flag(arg)) continue;
    const std::string flag = arg.substr(0, arg.find('='));
    std::string nearest;
    std::size_t best = 3;  // at most two edits away
    for (const CLI::Option* option : app.get_options()) {
      if (option->get_group().empty()) continue;  // hidden: refused anyway
      std::vector<std::string> names;
      for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
      for (const std::string& n : option->get_snames()) names.push_back("-" + n);
      for (const std::string& name : names)
        if (const std::size_t d = edit_distance(flag, name); d < best) best = d, nearest = name;
    }
    return "unknown flag " + flag + (nearest.empty() ? "" : " (did you mean " + nearest + "?)");
  }
  return "unexpected argument '" + (extras.empty() ? std::string() : extras.front()) + "'";
}

// --help wins over any error elsewhere on the line, as a user asking for help expects.
bool asks_for_help(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") return false;
    if (arg == "-h" || arg == "--help") return true;
  }
  return false;
}

std::string refusal(const std::string& expected, const std::string& text) {
  return "must be " + expected + ", not '" + text.substr(0, 64) + "'";
}

}  // namespace

CommandApp::CommandApp(const std::string& command, const std::string& description)
    : CLI::App(description, "reebdex " + command), command_(command) {
  // A flag given twice keeps its last value, as the hand-written parser before CLI11 did.
  option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  get_formatter()->column_width(34);
}

std::optional<int> CommandApp::parse_line(int argc, char** argv) {
  if (asks_for_help(argc, argv)) {
    std::fputs(help().c_str(), stdout);
    return 0;
  }
  try {
    parse(argc - 1, argv + 1);  // argv[1], the command, stands for the program name
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    std::fputs(help().c_str(), stdout);
    return 0;
  } catch (const CLI::ExtrasError&) {
    std::fprintf(stderr, "reebdex %s: %s\n", command_.c_str(),
                 unexpected_arguments(*this, remaining()).c_str());
  } catch (const CLI::ParseError& e) {
    // A hidden option's refusal comes without its name, as ": MESSAGE" (its message names it).
    const std::string what = e.what();
    std::fprintf(stderr, "reebdex %s: %s\n", command_.c_str(),
                 what.rfind(": ", 0) == 0 ? what.c_str() + 2 : what.c_str());
  }
  std::fprintf(stderr, "see 'reebdex %s --help' for its flags\n", command_.c_str());
  return 2;
}

CLI::Validator accepting(std::function<bool(const std::string&)> accepts, std::string expected) {
  return CLI::Validator(
      [accepts = std::move(accepts), expected = std::move(expected)](std::string& text) {
        return accepts(text) ? std::string() : refusal(expected, text);
      },
      "");
}

CLI::Validator whole_number(long long min, long long max) {
  return accepting(
      [min, max](const std::string& text) {
        long long v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        return ec == std::errc() && end == text.data() + text.size() && v >= min && v <= max;
      },
      "a whole number from " + std::to_string(min) + " to " + std::to_string(max));
}

CLI::Validator positive_number() {
  return accepting(
      [](const std::string& text) {
        double v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        return ec == std::errc() && end == text.data() + text.size() && std::isfinite(v) && v > 0;
      },
      "a number greater than 0");
}

}  // namespace reebdex
