// The command line of a `reebdex` subcommand, parsed by CLI11 the same way for every command:
// `reebdex COMMAND --help` prints its flags with their defaults on stdout (exit 0); an unknown
// flag, a missing value, or a value that does not parse or is out of range prints one line
// naming the flag, and a hint to --help, on stderr (exit 2).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>

namespace reebdex {

// CLI11's parse errors stay inside parse_line(): the commands see an exit code or their options.
class CommandApp : public CLI::App {
 public:
  // `command` as typed after `reebdex`; `description` heads the --help text.
  CommandApp(const std::string& command, const std::string& description);

  // Parses argv[2...] (argv[1] is the command). nullopt when the line parsed; otherwise the exit
  // code, with the help or the error already printed.
  std::optional<int> parse_line(int argc, char** argv);

 private:
  std::string command_;
};

// Validators whose refusals read "FLAG: must be EXPECTED, not 'TEXT'" once CLI11 names the flag.
CLI::Validator accepting(std::function<bool(const std::string&)> accepts, std::string expected);
CLI::Validator whole_number(long long min, long long max);
CLI::Validator positive_number();

// A positional (a name without '-') or a flag the command cannot go without; `type` is how
// --help shows its value.
template <class T>
CLI::Option* add_required(CLI::App& app, const std::string& name, T& target,
                          const std::string& type, const std::string& help) {
  return app.add_option(name, target, help)->required()->type_name(type);
}

// --NAME N: a whole number from min to max into `target`, its default shown by --help.
template <class Integer>
CLI::Option* add_whole_number(CLI::App& app, const std::string& name, Integer& target,
                              long long min, long long max, const std::string& help) {
  return app.add_option(name, target, help)
      ->capture_default_str()
      ->check(whole_number(min, max))
      ->type_name("N");
}

}  // namespace reebdex
