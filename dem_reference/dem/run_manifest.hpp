// The manifest of an aspi-dem output directory: the files the last run wrote there, so that a
// rerun removes what it does not write again and leaves every other file alone.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace aspi::dem {

/// The manifest's name in an output directory (the same file aspi keeps in its run folders).
inline constexpr const char* kManifestName = ".aspi-manifest";

/// Lists `written` (names relative to `dir`) as this run's files. A fresh run (`continued`
/// false) first removes the files the previous manifest lists and `written` does not (an
/// earlier run's snapshots, say); a resumed run keeps the previous list and adds `written`.
/// Files no manifest lists are never touched. Throws std::runtime_error when it cannot write.
void update_manifest(const std::filesystem::path& dir, const std::set<std::string>& written,
                     bool continued);

}  // namespace aspi::dem
