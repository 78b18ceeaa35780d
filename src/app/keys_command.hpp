// `aspi keys [KIND...]`: the input reference (every key, unit, default, meaning) as Markdown.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace aspi::app {

struct KeysOptions {
  std::vector<std::string> kinds;  ///< case, soil, interface, pipeline, calibration (all: empty)
  std::string readme;              ///< rewrite the generated block of this file instead
  bool quiet = false;
};

/// Registers the `keys` subcommand on `app`, filling `options`; returns it.
CLI::App* add_keys_command(CLI::App& app, KeysOptions& options);

/// Prints the reference of the chosen kinds on stdout, or (with --doc) rewrites the text
/// between the generated-reference markers of that file. Returns 0, or 2 for an unknown kind or
/// a file without the markers.
int keys_command(const KeysOptions& options);

}  // namespace aspi::app
