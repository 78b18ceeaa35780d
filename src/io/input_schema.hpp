// Declared input schemas: every key a reader accepts, with its value, default and meaning, so the
// readers' key checks and the generated input reference (`aspi keys`, README) are one table.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/input_node.hpp"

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
  std::string meaning{};               ///< one line: what it is, range, sign convention
  std::vector<std::string> choices{};  ///< the values a choice key allows (choice() checks them)
  std::vector<std::string> only{};     ///< variants of the section that accept it (empty: all)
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

  /// Keys that no expect_keys call of this process has accepted since the last reset_usage():
  /// a test reads every kind of input and requires this to be empty, so that the schema holds
  /// no key that its reader does not take.
  std::vector<std::string> never_accepted() const;
  void reset_usage() const;

 private:
  struct Usage;
  std::string path_, selector_, note_;
  std::vector<InputKey> keys_;
  std::shared_ptr<Usage> usage_;
};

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
