// Declared input schemas: every key a reader accepts, with its value, default and meaning, so the
// readers' key checks and the generated input reference (`aspi keys`, README) are one table.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/dimension.hpp"
#include "io/input_node.hpp"
#include "io/value_range.hpp"

namespace aspi::io {

/// One key of a YAML mapping as a user writes it.
struct InputKey {
  std::string name;  ///< the key as written in the file
  /// What the value is: a dimension ("length", "pressure", "force/length": written with a unit,
  /// see core::parse_quantity), "number" (plain, dimensionless), "integer", "text", "path or
  /// mapping", "mapping", "list", ...; empty for a choice key (the choices are shown).
  std::string value;
  /// "required", or what applies when the key is absent ("0.01 mm", "none", "Jaky").
  std::string need;
  std::string meaning{};               ///< one line: what it is, sign convention
  std::vector<std::string> choices{};  ///< the values a choice key allows (choice() checks them)
  std::vector<std::string> only{};     ///< variants of the section that accept it (empty: all)
  /// The values accepted, as the reference shows them after the meaning ("in (0, 10 m]",
  /// "> 0"; see parse_range), for a key whose value is one dimension; InputSection::read
  /// checks them. Empty: no fixed range (a range that depends on other keys is in the meaning
  /// and checked by the reader).
  std::string range{};
};

/// One mapping of an input file: the root, `pipe`, `soil_zones[]` (each element of a list), ...
/// A section may have variants (the `law:` of a spring, the `type:` of a protocol): a key with a
/// non-empty `only` is accepted in those variants alone. Sections are built once (static) and
/// then only read; the record of accepted keys is thread-safe.
class InputSection {
 public:
  /// `path`: the mapping's key path from the file's root ("" for the root, "pipe.steel",
  /// "soil_zones[].axial"). `selector`: what picks the variant, for the reference ("law",
  /// "kind"), empty when the section has one shape. `note`: a sentence shown under the table.
  InputSection(std::string path, std::string selector, std::vector<InputKey> keys,
               std::string note = "");

  const std::string& path() const { return path_; }
  const std::string& selector() const { return selector_; }
  const std::string& note() const { return note_; }
  const std::vector<InputKey>& keys() const { return keys_; }

  /// The key `name`; std::logic_error (a programming error) when the schema lacks it.
  const InputKey& key(const std::string& name) const;
  /// The variants: the choices of the selector key (when it is a key here) and every `only`.
  std::vector<std::string> variants() const;
  /// Keys accepted in `variant` ("" = the keys without `only`), in declaration order;
  /// std::logic_error for a variant the section does not have.
  std::vector<std::string> allowed(const std::string& variant = "") const;

  /// Rejects any key of `node` not accepted in `variant` (InputNode::expect_keys: file, line,
  /// column and "did you mean"), and a key declared "text" whose value is a list or a mapping;
  /// records the accepted keys as used (see never_accepted).
  void expect_keys(const InputNode& node, const std::string& variant = "") const;
  /// node.choice(key, the schema's choices of `key`); std::logic_error if `key` has none.
  std::string choice(const InputNode& node, const std::string& key) const;

  /// The dimension the `value` of `key` names ("length", "pressure", "number" = dimensionless,
  /// ...; see value_dimension); std::logic_error when it names none.
  core::Dimension dimension(const std::string& key) const;
  /// The range of `key` in SI (unbounded when it declares none).
  ValueRange range(const std::string& key) const;
  /// The required value of `key` in `node`, in SI: read with the key's dimension and checked
  /// against its range (InputNode::quantity_in, or number_in for a "number"), so the message
  /// gives file, line, column, key and the range.
  double read(const InputNode& node, const std::string& key) const;
  /// read() against `range` instead of the key's own: for bounds that depend on other values
  /// (the meaning states them, "in (0, D/2)").
  double read_in(const InputNode& node, const std::string& key, const ValueRange& range) const;
  /// read() when `node` has `key`, else `absent` (SI).
  double read_or(const InputNode& node, const std::string& key, double absent) const;
  /// read() when `node` has `key`, else nullopt.
  std::optional<double> read_optional(const InputNode& node, const std::string& key) const;
  /// The required whole number of an "integer" key, checked against its range ("in [1,
  /// 100000]"): file, line, column, key, "must be an integer in [1, 100000]; got 0".
  int read_integer(const InputNode& node, const std::string& key) const;
  /// read_integer() when `node` has `key`, else `absent`.
  int read_integer_or(const InputNode& node, const std::string& key, int absent) const;

  /// Keys that no expect_keys call of this process has accepted since the last reset_usage():
  /// a test reads every kind of input and requires this to be empty, so that the schema holds
  /// no key that its reader does not take.
  std::vector<std::string> never_accepted() const;
  void reset_usage() const;

 private:
  struct Usage;
  std::string path_, selector_, note_;
  std::vector<InputKey> keys_;
  std::vector<ValueRange> ranges_;  // of keys_, parsed from their `range`
  std::shared_ptr<Usage> usage_;
};

/// The dimension a key's `value` names: "number" (dimensionless), "length", "pressure",
/// "angle", "force/length", "pressure/length", "unit weight", "density", "1/length",
/// "1/pressure", "1/temperature", "temperature difference", "surface tension", "velocity",
/// "acceleration", also as the first alternative of a value ("number or `auto`", "length,
/// `fixed` or `free`": read() reads that alternative); nullopt for anything else (text,
/// integer, mapping, ...).
std::optional<core::Dimension> value_dimension(const std::string& value);

/// One kind of input file (element-test cases, soil models, pipelines, ...) and its sections.
class InputSchema {
 public:
  /// `id` names it on the command line (`aspi keys pipeline`); `intro` is a paragraph of
  /// Markdown shown under the title.
  InputSchema(std::string id, std::string title, std::string intro,
              std::vector<InputSection> sections);

  const std::string& id() const { return id_; }
  const std::string& title() const { return title_; }
  const std::vector<InputSection>& sections() const { return sections_; }
  /// The section at `path`; std::logic_error when there is none.
  const InputSection& section(const std::string& path) const;

  /// The reference as Markdown: a `###` heading, the intro, one table `key | with | value |
  /// default | meaning` (full key paths, `[]` for each element of a list) and the notes.
  std::string markdown() const;

 private:
  std::string id_, title_, intro_;
  std::vector<InputSection> sections_;
};

}  // namespace aspi::io
