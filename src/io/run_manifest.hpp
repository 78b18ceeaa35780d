// The manifest of a run directory: which files the last run wrote there, so that a rerun into
// the same directory removes what it does not write again and leaves every other file alone.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace aspi::io {

/// The manifest's name inside a run directory.
inline constexpr const char* kManifestName = ".aspi-manifest";

/// The names (relative to `directory`) listed in its manifest; empty when it has none. Lines
/// that are not a plain relative name (absolute, with "..", empty) are skipped.
std::set<std::string> read_manifest(const std::filesystem::path& directory);

/// Records that this run owns `written` in `directory`. A fresh run (`continued` false) first
/// removes the files of the previous manifest that are not in `written` (stale outputs of an
/// earlier run: another kind of case, fewer VTU steps, no report), and lists `written` alone; a
/// continued run (--resume) keeps the previous list and adds `written`. Files that no manifest
/// lists are never touched. The manifest is written atomically; a failure throws
/// std::runtime_error naming it.
void update_manifest(const std::filesystem::path& directory, const std::set<std::string>& written,
                     bool continued);

/// Adds `name` to the manifest of `directory` (which must exist), keeping every name listed
/// already: RunDirectory's journal, written atomically before the file itself.
void add_to_manifest(const std::filesystem::path& directory, const std::string& name);

}  // namespace aspi::io
