// Typed, unit-checked access to YAML input with file:line:column errors (wraps a YAML::Node).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dimension.hpp"
#include "core/errors.hpp"
#include "io/value_range.hpp"

namespace aspi::io {

/// One node of a YAML input file, with the file it came from and its key path from the root
/// ("interface.delta_peak", "layers[2].phi"). Every reader throws core::InputError carrying the
/// file, the 1-based line and column of the offending value (or key) and the full key path.
///
/// Conventions:
/// - Dimensional values are strings with a unit ("34 kPa"); see core::parse_quantity.
///   Dimensionless values are plain numbers.
/// - A key whose value is null (`key:` or `key: ~`) counts as absent: has() is false, find()
///   is empty, the *_or readers return their default and the required readers report it.
/// - Duplicate keys in a mapping are rejected when the file is loaded.
/// - Copying an InputNode is cheap and shares the tree; the tree is never modified.
class InputNode {
 public:
  /// Loads and parses a YAML file. A missing or unreadable file is an InputError without line;
  /// malformed YAML gives the line and column of the parser's error.
  static InputNode load_file(const std::filesystem::path& file);
  /// Parses YAML text; `pseudo_file` is shown as the file name in errors and is the base for
  /// relative paths (tests).
  static InputNode from_string(const std::string& yaml, const std::string& pseudo_file);

  InputNode(const InputNode& other);
  // yaml-cpp's Node::operator= would overwrite the *shared* node; this rebinds only this handle.
  // (No move operations: a move is this copy, which is cheap.)
  InputNode& operator=(const InputNode& other);
  ~InputNode() = default;

  // --- mapping access -----------------------------------------------------------------------
  /// True when this is a mapping holding `key` with a non-null value.
  bool has(const std::string& key) const;
  /// The value of a required key; missing -> InputError at this mapping's location.
  InputNode at(const std::string& key) const;
  /// The value of an optional key, or nullopt.
  std::optional<InputNode> find(const std::string& key) const;

  // --- typed readers (SI results) -----------------------------------------------------------
  /// A quantity with a unit, returned in SI, checked against `dimension`.
  double quantity(const std::string& key, const core::Dimension& dimension) const;
  double quantity_or(const std::string& key, const core::Dimension& dimension,
                     double default_si) const;
  /// A plain (dimensionless) number; a value with a unit is an error.
  double number(const std::string& key) const;
  double number_or(const std::string& key, double default_value) const;
  /// A plain integer ("3"; "3.0" and "3 mm" are errors).
  int integer(const std::string& key) const;
  int integer_or(const std::string& key, int default_value) const;
  /// true/false (also yes/no, on/off, any case).
  bool boolean(const std::string& key) const;
  bool boolean_or(const std::string& key, bool default_value) const;
  /// A scalar as written.
  std::string text(const std::string& key) const;
  std::string text_or(const std::string& key, const std::string& default_value) const;
  /// A scalar that must be one of `allowed` (the error lists them, with a "did you mean").
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;

  /// quantity() checked against [lo_si, hi_si] (bounds in SI; use +-infinity for none). The
  /// message shows the bounds in the unit the user wrote: "must be in [0, 90) deg; got 95 deg".
  double quantity_in(const std::string& key, const core::Dimension& dimension, double lo_si,
                     double hi_si, bool lo_inclusive = true, bool hi_inclusive = true) const;
  /// number() checked against [lo, hi]: "must be in [0, 0.5); got 0.7".
  double number_in(const std::string& key, double lo, double hi, bool lo_inclusive = true,
                   bool hi_inclusive = true) const;

  /// Rejects any key of this mapping not in `allowed`, at that key's line and column:
  /// "unknown key 'delta_peek' (did you mean 'delta_peak'?)". A null node passes.
  void expect_keys(const std::vector<std::string>& allowed) const;

  /// Throws InputError for `key` of this node (at its value if present, else at this node);
  /// an empty key means this node itself.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Location of the value of `key` (of this node when key is "" or absent).
  core::SourceLocation location(const std::string& key = "") const;

  // --- files --------------------------------------------------------------------------------
  /// A path given under `key`, relative paths resolved against the directory of file().
  std::filesystem::path path(const std::string& key) const;
  /// The file this node came from (the pseudo file name for from_string).
  std::filesystem::path file() const { return file_; }
  /// If the value of `key` is a string, loads that YAML file (path() rules) and returns its
  /// root mapping, whose key path continues this one ("soil.phi" in the included file); if it
  /// is a mapping, returns it. Anything else is an error.
  InputNode include_or_inline(const std::string& key) const;
  /// A file this node's tree was read from.
  struct SourceFile {
    std::filesystem::path file;  ///< as given to load_file (from_string: the pseudo file) or
                                 ///< as resolved by path() for an include
    std::string text;            ///< its whole text as read and parsed
  };
  /// The files read so far for this node's tree (shared by all its nodes), in the order read:
  /// the root first, then every file included by include_or_inline under it, nested includes
  /// too. What a run read, as it read it.
  const std::vector<SourceFile>& sources() const { return *sources_; }

  // --- sequences and node inspection --------------------------------------------------------
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  /// Number of elements of a sequence or entries of a mapping (0 for null; a scalar is an
  /// error).
  std::size_t size() const;
  /// Element `index` of a sequence (key path "key[index]").
  InputNode operator[](std::size_t index) const;
  /// Mapping keys in file order (empty for anything but a mapping).
  std::vector<std::string> keys() const;
  /// A sequence of quantities ("[1 mm, 2.5 mm]"), each in SI.
  std::vector<double> quantity_list(const std::string& key, const core::Dimension& dimension) const;

  /// Readers for this node itself (sequence elements).
  double as_quantity(const core::Dimension& dimension) const;
  /// as_quantity() checked against a range in SI (the message shows it in the user's unit).
  double as_quantity_in(const core::Dimension& dimension, const ValueRange& range) const;
  double as_number() const;
  std::string as_text() const;

  /// Key path from the root ("" for the root).
  std::string key_path() const { return key_path_; }
  /// The wrapped YAML node (read-only escape hatch).
  const YAML::Node& yaml() const { return node_; }

 private:
  InputNode(const YAML::Node& node, std::filesystem::path file, std::string key_path,
            std::shared_ptr<std::vector<SourceFile>> sources);

  struct Entry {
    YAML::Node key;
    YAML::Node value;
  };
  std::optional<Entry> entry(const std::string& key) const;  // present, possibly null
  Entry required(const std::string& key) const;              // present and non-null
  std::string child_path(const std::string& key) const;
  core::SourceLocation mark_location(const YAML::Node& node) const;
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& key_path,
                            const std::string& message) const;
  // Readers of one value node; `key_path` names it in errors.
  std::string scalar_of(const YAML::Node& value, const std::string& key_path,
                        const std::string& what) const;
  double quantity_of(const YAML::Node& value, const std::string& key_path,
                     const core::Dimension& dimension) const;
  double number_of(const YAML::Node& value, const std::string& key_path) const;
  /// quantity_of() checked against `range`, the bounds in the unit written in `value`.
  double quantity_in_range(const YAML::Node& value, const std::string& key_path,
                           const core::Dimension& dimension, const ValueRange& range) const;

  YAML::Node node_;
  std::filesystem::path file_;
  std::string key_path_;
  std::shared_ptr<std::vector<SourceFile>> sources_;  // shared by the root's nodes
};

}  // namespace aspi::io
