// YAML input reading behind input_node.hpp: lookups, typed readers and located errors.
#include "io/input_node.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/did_you_mean.hpp"
#include "core/quantity.hpp"
#include "io/input_file.hpp"
#include "io/value_range.hpp"

namespace aspi::io {
namespace {

namespace fs = std::filesystem;

// yaml-cpp marks are 0-based with -1 for "none"; SourceLocation is 1-based with 0 for "none".
core::SourceLocation to_location(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0 || mark.column < 0) {
    return core::SourceLocation{file, 0, 0};
  }
  return core::SourceLocation{file, mark.line + 1, mark.column + 1};
}

std::string join(const std::vector<std::string>& words, const std::string& separator,
                 const std::string& quote) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) {
      out += separator;
    }
    out += quote;
    out += words[i];
    out += quote;
  }
  return out;
}

std::string trim(const std::string& text) {
  const char* ws = " \t\r\n";
  const std::size_t first = text.find_first_not_of(ws);
  if (first == std::string::npos) {
    return "";
  }
  return text.substr(first, text.find_last_not_of(ws) - first + 1);
}

std::string node_kind(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) {
    return "nothing";
  }
  if (node.IsMap()) {
    return "a mapping";
  }
  if (node.IsSequence()) {
    return "a list";
  }
  return "\"" + node.Scalar() + "\"";
}

// Parses the whole string as a finite double (a leading '+' is allowed).
bool parse_plain_number(const std::string& text, double& value) {
  const std::string t = trim(text);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-') {
    ++first;
  }
  const auto [end, error] = std::from_chars(first, last, value, std::chars_format::general);
  return error == std::errc() && end == last && first != last && std::isfinite(value);
}

// Values (scalars, lists, mappings) a document may stand for with its aliases expanded: far
// above any case (a 1e6-element pipeline is written with a handful), and walked in well under a
// second.
constexpr std::size_t kMaxExpandedNodes = 2000000;

// Rejects duplicate keys, which yaml-cpp silently accepts (the first one would win), and
// bounds the tree as the readers will walk it: an alias (`*name`) stands for its whole anchored
// node, so ten nested aliases of ten can stand for 1e10 nodes in a 1 kB file. `budget` counts
// the nodes left to visit, aliases expanded.
void check_duplicates(const YAML::Node& node, const std::string& file, int depth,
                      std::size_t& budget) {
  if (depth > 200) {
    throw core::InputError(to_location(file, node.Mark()), "",
                           "nested more than 200 levels deep (an alias cycle?)");
  }
  if (budget == 0) {
    throw core::InputError(to_location(file, node.Mark()), "",
                           "the document stands for more than " +
                               std::to_string(kMaxExpandedNodes) +
                               " values once its aliases (*name) are expanded; write the "
                               "values out or use fewer nested aliases");
  }
  --budget;
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar()) {
        const std::string& key = it->first.Scalar();
        const auto [where, inserted] = seen.emplace(key, it->first.Mark());
        if (!inserted) {
          throw core::InputError(
              to_location(file, it->first.Mark()), key,
              "duplicate key (first given at line " + std::to_string(where->second.line + 1) + ")");
        }
      }
      check_duplicates(it->second, file, depth + 1, budget);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& element : node) {
      check_duplicates(element, file, depth + 1, budget);
    }
  }
}

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp reports a tab in the indentation as some other fault ("illegal map value").
    std::string hint;
    int line = 1;
    for (std::size_t i = 0; i < text.size() && hint.empty(); ++line) {
      const std::size_t end = std::min(text.find('\n', i), text.size());
      const std::size_t first = std::min(text.find_first_not_of(" \t", i), end);
      if (text.compare(i, first - i, std::string(first - i, ' ')) != 0)
        hint =
            " (line " + std::to_string(line) + " is indented with a tab; YAML indents with spaces)";
      i = end + 1;
    }
    throw core::InputError(to_location(file, e.mark), "", "malformed YAML: " + e.msg + hint);
  }
  std::size_t budget = kMaxExpandedNodes;
  check_duplicates(root, file, 0, budget);
  return root;
}

}  // namespace

// --- construction ---------------------------------------------------------------------------

InputNode::InputNode(const YAML::Node& node, std::filesystem::path file, std::string key_path,
                     std::shared_ptr<std::vector<SourceFile>> sources)
    : node_(node),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      sources_(std::move(sources)) {}

InputNode::InputNode(const InputNode& other) = default;

InputNode& InputNode::operator=(const InputNode& other) {
  if (this != &other) {
    node_.reset(other.node_);
    file_ = other.file_;
    key_path_ = other.key_path_;
    sources_ = other.sources_;
  }
  return *this;
}

InputNode InputNode::load_file(const std::filesystem::path& file) {
  std::string text = read_input_file(file);
  YAML::Node node = parse_yaml(text, file.string());
  return InputNode(
      node, file, "",
      std::make_shared<std::vector<SourceFile>>(std::vector<SourceFile>{{file, std::move(text)}}));
}

InputNode InputNode::from_string(const std::string& yaml, const std::string& pseudo_file) {
  return InputNode(
      parse_yaml(yaml, pseudo_file), pseudo_file, "",
      std::make_shared<std::vector<SourceFile>>(std::vector<SourceFile>{{pseudo_file, yaml}}));
}

// --- helpers --------------------------------------------------------------------------------

std::string InputNode::child_path(const std::string& key) const {
  if (key.empty()) {
    return key_path_;
  }
  return key_path_.empty() ? key : key_path_ + "." + key;
}

core::SourceLocation InputNode::mark_location(const YAML::Node& node) const {
  if (!node.IsDefined()) {
    return core::SourceLocation{file_.string(), 0, 0};
  }
  return to_location(file_.string(), node.Mark());
}

void InputNode::fail_at(const YAML::Node& node, const std::string& key_path,
                        const std::string& message) const {
  core::SourceLocation where = mark_location(node);
  if (where.line == 0) {
    where = mark_location(node_);
  }
  throw core::InputError(where, key_path, message);
}

std::optional<InputNode::Entry> InputNode::entry(const std::string& key) const {
  if (!node_.IsMap()) {
    return std::nullopt;
  }
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return Entry{it->first, it->second};
    }
  }
  return std::nullopt;
}

InputNode::Entry InputNode::required(const std::string& key) const {
  if (!node_.IsMap()) {
    const std::string what = key_path_.empty() ? "the file" : "this key";
    fail_at(
        node_, key_path_,
        "expected " + what + " to be a mapping with key '" + key + "'; got " + node_kind(node_));
  }
  const std::optional<Entry> found = entry(key);
  if (!found) {
    std::vector<std::string> present = keys();
    const std::string suggestion = core::closest_match(key, present);
    fail_at(node_, child_path(key),
            "missing required key '" + key + "'" +
                (suggestion.empty() ? "" : " (found '" + suggestion + "': a typo?)"));
  }
  if (found->value.IsNull()) {
    fail_at(found->key, child_path(key), "key has no value");
  }
  return *found;
}

std::string InputNode::scalar_of(const YAML::Node& value, const std::string& key_path,
                                 const std::string& what) const {
  if (!value.IsScalar()) {
    fail_at(value, key_path, "expected " + what + "; got " + node_kind(value));
  }
  return value.Scalar();
}

double InputNode::quantity_of(const YAML::Node& value, const std::string& key_path,
                              const core::Dimension& dimension) const {
  const std::string text =
      scalar_of(value, key_path, "a quantity such as \"" + dimension.example() + "\"");
  try {
    return core::parse_quantity(text, dimension);
  } catch (const core::QuantityError& e) {
    fail_at(value, key_path, e.what());
  }
}

double InputNode::number_of(const YAML::Node& value, const std::string& key_path) const {
  const std::string text = scalar_of(value, key_path, "a plain number");
  double number = 0.0;
  if (parse_plain_number(text, number)) {
    return number;
  }
  bool has_unit = false;
  try {
    has_unit = !core::split_quantity(text).unit.empty();
  } catch (const core::QuantityError&) {
    has_unit = false;
  }
  if (has_unit) {
    fail_at(value, key_path, "dimensionless key, give a plain number; got \"" + text + "\"");
  }
  fail_at(value, key_path, "expected a plain finite number; got \"" + text + "\"");
}

// --- mapping access -------------------------------------------------------------------------

bool InputNode::has(const std::string& key) const {
  const std::optional<Entry> found = entry(key);
  return found.has_value() && !found->value.IsNull();
}

InputNode InputNode::at(const std::string& key) const {
  return InputNode(required(key).value, file_, child_path(key), sources_);
}

std::optional<InputNode> InputNode::find(const std::string& key) const {
  if (!has(key)) {
    return std::nullopt;
  }
  return at(key);
}

// --- typed readers --------------------------------------------------------------------------

double InputNode::quantity(const std::string& key, const core::Dimension& dimension) const {
  return quantity_of(required(key).value, child_path(key), dimension);
}

double InputNode::quantity_or(const std::string& key, const core::Dimension& dimension,
                              double default_si) const {
  return has(key) ? quantity(key, dimension) : default_si;
}

double InputNode::number(const std::string& key) const {
  return number_of(required(key).value, child_path(key));
}

double InputNode::number_or(const std::string& key, double default_value) const {
  return has(key) ? number(key) : default_value;
}

int InputNode::integer(const std::string& key) const {
  const Entry found = required(key);
  const std::string text = trim(scalar_of(found.value, child_path(key), "an integer"));
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+' && first + 1 != last && first[1] != '-') {
    ++first;
  }
  long long value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc() && end == last && first != last &&
      value >= std::numeric_limits<int>::min() && value <= std::numeric_limits<int>::max()) {
    return static_cast<int>(value);
  }
  fail_at(found.value, child_path(key), "expected an integer; got \"" + text + "\"");
}

int InputNode::integer_or(const std::string& key, int default_value) const {
  return has(key) ? integer(key) : default_value;
}

bool InputNode::boolean(const std::string& key) const {
  const Entry found = required(key);
  std::string text = trim(scalar_of(found.value, child_path(key), "true or false"));
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (text == "true" || text == "yes" || text == "on") {
    return true;
  }
  if (text == "false" || text == "no" || text == "off") {
    return false;
  }
  fail_at(found.value, child_path(key),
          "expected true or false; got \"" + found.value.Scalar() + "\"");
}

bool InputNode::boolean_or(const std::string& key, bool default_value) const {
  return has(key) ? boolean(key) : default_value;
}

std::string InputNode::text(const std::string& key) const {
  return scalar_of(required(key).value, child_path(key), "a text value");
}

std::string InputNode::text_or(const std::string& key, const std::string& default_value) const {
  return has(key) ? text(key) : default_value;
}

std::string InputNode::choice(const std::string& key,
                              const std::vector<std::string>& allowed) const {
  const Entry found = required(key);
  std::string value = scalar_of(found.value, child_path(key), "one of " + join(allowed, ", ", "'"));
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) {
    return value;
  }
  const std::string suggestion = core::closest_match(value, allowed);
  fail_at(found.value, child_path(key),
          "must be one of " + join(allowed, ", ", "'") + "; got '" + value + "'" +
              (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
}

double InputNode::quantity_in(const std::string& key, const core::Dimension& dimension,
                              double lo_si, double hi_si, bool lo_inclusive,
                              bool hi_inclusive) const {
  return quantity_in_range(required(key).value, child_path(key), dimension,
                           {lo_si, hi_si, lo_inclusive, hi_inclusive});
}

double InputNode::quantity_in_range(const YAML::Node& value, const std::string& key_path,
                                    const core::Dimension& dimension,
                                    const ValueRange& range) const {
  const double v = quantity_of(value, key_path, dimension);
  if (range.contains(v)) return v;
  // Show the bounds in the user's unit. A temperature difference has no 273.15 offset.
  const std::string written = trim(value.Scalar());
  const std::string unit = core::split_quantity(written).unit;
  const core::Unit parsed = core::parse_unit(unit);
  const double offset = dimension.is_difference ? 0.0 : parsed.offset;
  const auto to_user = [&](double si) { return (si - offset) / parsed.factor; };
  fail_at(value, key_path,
          "must be " +
              describe_bounds(to_user(range.lo), to_user(range.hi), range.lo_inclusive,
                              range.hi_inclusive, unit) +
              "; got " + written);
}

double InputNode::number_in(const std::string& key, double lo, double hi, bool lo_inclusive,
                            bool hi_inclusive) const {
  const Entry found = required(key);
  const double value = number_of(found.value, child_path(key));
  if (ValueRange{lo, hi, lo_inclusive, hi_inclusive}.contains(value)) {
    return value;
  }
  fail_at(found.value, child_path(key),
          "must be " + describe_bounds(lo, hi, lo_inclusive, hi_inclusive, "") + "; got " +
              trim(found.value.Scalar()));
}

void InputNode::expect_keys(const std::vector<std::string>& allowed) const {
  if (is_null()) {
    return;
  }
  if (!node_.IsMap()) {
    fail_at(node_, key_path_, "expected a mapping; got " + node_kind(node_));
  }
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      fail_at(it->first, key_path_, "mapping keys must be plain names");
    }
    const std::string& key = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) {
      continue;
    }
    const std::string suggestion = core::closest_match(key, allowed);
    const std::string hint = suggestion.empty() ? "; allowed keys: " + join(allowed, ", ", "")
                                                : " (did you mean '" + suggestion + "'?)";
    fail_at(it->first, child_path(key), "unknown key '" + key + "'" + hint);
  }
}

void InputNode::fail(const std::string& key, const std::string& message) const {
  throw core::InputError(location(key), child_path(key), message);
}

core::SourceLocation InputNode::location(const std::string& key) const {
  core::SourceLocation own = mark_location(node_);
  if (key.empty()) {
    return own;
  }
  const std::optional<Entry> found = entry(key);
  if (!found) {
    return own;
  }
  core::SourceLocation value =
      found->value.IsNull() ? core::SourceLocation{} : mark_location(found->value);
  if (value.line > 0) {
    return value;
  }
  const core::SourceLocation at_key = mark_location(found->key);
  return at_key.line > 0 ? at_key : own;
}

// --- files ----------------------------------------------------------------------------------

std::filesystem::path InputNode::path(const std::string& key) const {
  const Entry found = required(key);
  const std::string written = scalar_of(found.value, child_path(key), "a file path");
  if (trim(written).empty()) {
    fail_at(found.value, child_path(key), "empty file path");
  }
  const fs::path given(written);
  if (given.is_absolute()) {
    return given.lexically_normal();
  }
  return (file_.parent_path() / given).lexically_normal();
}

InputNode InputNode::include_or_inline(const std::string& key) const {
  const Entry found = required(key);
  if (found.value.IsMap()) {
    return InputNode(found.value, file_, child_path(key), sources_);
  }
  if (!found.value.IsScalar()) {
    fail_at(found.value, child_path(key),
            "expected a file name or an inline mapping; got " + node_kind(found.value));
  }
  const fs::path included = path(key);
  const std::string what = not_a_regular_file(included);
  if (what == "no such file") {
    fail_at(found.value, child_path(key), "included file '" + included.string() + "' not found");
  }
  if (!what.empty()) {
    fail_at(found.value, child_path(key),
            "included file '" + included.string() + "' is " + what + ", not a regular file");
  }
  std::string text;
  try {
    text = read_input_file(included);
  } catch (const core::InputError& e) {
    fail_at(found.value, child_path(key), std::string("included file ") + e.what());
  }
  InputNode root(parse_yaml(text, included.string()), included, child_path(key), sources_);
  if (!root.node_.IsMap()) {
    throw core::InputError(
        root.location(), child_path(key),
        "expected a mapping at the top of the included file; got " + node_kind(root.node_));
  }
  sources_->push_back({included, std::move(text)});
  return root;
}

// --- sequences ------------------------------------------------------------------------------

std::size_t InputNode::size() const {
  if (is_null()) {
    return 0;
  }
  if (node_.IsScalar()) {
    fail_at(node_, key_path_, "expected a list or a mapping; got a scalar");
  }
  return node_.size();
}

InputNode InputNode::operator[](std::size_t index) const {
  if (!node_.IsSequence()) {
    fail_at(node_, key_path_, "expected a list; got " + node_kind(node_));
  }
  if (index >= node_.size()) {
    fail_at(node_, key_path_,
            "list has " + std::to_string(node_.size()) + " elements; element " +
                std::to_string(index) + " requested");
  }
  return InputNode(node_[index], file_, key_path_ + "[" + std::to_string(index) + "]", sources_);
}

std::vector<std::string> InputNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) {
    return out;
  }
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar()) {
      out.push_back(it->first.Scalar());
    }
  }
  return out;
}

std::vector<double> InputNode::quantity_list(const std::string& key,
                                             const core::Dimension& dimension) const {
  const Entry found = required(key);
  if (!found.value.IsSequence()) {
    fail_at(found.value, child_path(key),
            "expected a list of quantities, e.g. [" + dimension.example() + ", " +
                dimension.example() + "]; got " + node_kind(found.value));
  }
  std::vector<double> values;
  values.reserve(found.value.size());
  for (std::size_t i = 0; i < found.value.size(); ++i) {
    values.push_back(
        quantity_of(found.value[i], child_path(key) + "[" + std::to_string(i) + "]", dimension));
  }
  return values;
}

double InputNode::as_quantity(const core::Dimension& dimension) const {
  return quantity_of(node_, key_path_, dimension);
}

double InputNode::as_quantity_in(const core::Dimension& dimension, const ValueRange& range) const {
  return quantity_in_range(node_, key_path_, dimension, range);
}

double InputNode::as_number() const { return number_of(node_, key_path_); }

std::string InputNode::as_text() const { return scalar_of(node_, key_path_, "a text value"); }

}  // namespace aspi::io
