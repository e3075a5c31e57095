// Running one of the reader's probes (reader/reader_probes.h) through the daemon's own way of
// starting it (run_reader): the real executable, behind the real sandbox.
#pragma once

#include <string>
#include <string_view>

#include "core/reading/reader_process.h"

namespace reebdex::testing {

inline Result<std::string> run_probe(const std::string& name, std::string_view input = "",
                                     const ChildLimits& limits = {},
                                     const AnalysisDeadline* deadline = nullptr) {
  ReaderCommand command;
  command.task = "probe";
  command.probe = name;
  return run_reader(command, input, limits, deadline);
}

}  // namespace reebdex::testing
