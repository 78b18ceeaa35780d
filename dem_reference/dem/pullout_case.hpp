// The case reader's pull-out section (`kind: pullout`).
#pragma once

#include <string>

#include "dem/case_file.hpp"
#include "dem/case_reader.hpp"

namespace aspi::dem {

/// Reads the pull-out keys of a case file (after kind, title, threads) into c.pullout and
/// c.output. Throws CaseError.
void read_pullout(Reader& r, const YAML::Node& root, const std::string& path, CaseSpec& c);

}  // namespace aspi::dem
