// Declared input schemas: key checks for the readers and the Markdown input reference.
#include "io/input_schema.hpp"

#include <algorithm>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace aspi::io {

struct InputSection::Usage {
  std::mutex mutex;
  std::set<std::string> accepted;
};

namespace {

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

/// A table cell: '|' would end the cell, a newline the row.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string code_list(const std::vector<std::string>& values, const std::string& prefix = "") {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? ", `" : "`") + prefix + values[i] + "`";
  return out;
}

const struct {
  const char* value;
  core::Dimension dimension;
} kValueDimensions[] = {
    {"number", core::dim::dimensionless},
    {"length", core::dim::length},
    {"pressure", core::dim::pressure},
    {"angle", core::dim::angle},
    {"force/length", core::dim::force_per_length},
    {"pressure/length", core::dim::stiffness_per_area},
    {"unit weight", core::dim::unit_weight},
    {"density", core::dim::density},
    {"1/length", core::dim::inverse_length},
    {"1/pressure", core::dim::inverse_pressure},
    {"1/temperature", core::dim::inverse_temperature},
    {"temperature difference", core::dim::temperature_difference},
    {"surface tension", core::dim::surface_tension},
    {"velocity", core::dim::velocity},
    {"acceleration", core::dim::acceleration},
};

}  // namespace

std::optional<core::Dimension> value_dimension(const std::string& value) {
  // The value as a whole, or its first alternative ("number or `auto`", "length, `fixed` or
  // `free`", "length (table: list)").
  std::size_t end = value.size();
  for (const char* cut : {" or ", ", ", " ("}) end = std::min(end, value.find(cut));
  const std::string head = value.substr(0, end);
  for (const auto& v : kValueDimensions)
    if (head == v.value) return v.dimension;
  return std::nullopt;
}

InputSection::InputSection(std::string path, std::string selector, std::vector<InputKey> keys,
                           std::string note)
    : path_(std::move(path)),
      selector_(std::move(selector)),
      note_(std::move(note)),
      keys_(std::move(keys)),
      usage_(std::make_shared<Usage>()) {
  std::set<std::string> names;
  for (const InputKey& k : keys_) {
    if (!names.insert(k.name).second)
      throw std::logic_error("input schema '" + path_ + "': key '" + k.name + "' declared twice");
    ranges_.emplace_back();
    if (k.range.empty()) continue;
    const std::optional<core::Dimension> d =
        k.value == "integer" ? std::optional(core::dim::dimensionless) : value_dimension(k.value);
    if (!d)
      throw std::logic_error("input schema '" + path_ + "': key '" + k.name + "' has a range but " +
                             "its value '" + k.value + "' is not a dimension");
    try {
      ranges_.back() = parse_range(k.range, *d);
    } catch (const std::invalid_argument& e) {
      throw std::logic_error("input schema '" + path_ + "': key '" + k.name + "': " + e.what());
    }
  }
}

const InputKey& InputSection::key(const std::string& name) const {
  for (const InputKey& k : keys_)
    if (k.name == name) return k;
  throw std::logic_error("input schema '" + path_ + "' has no key '" + name + "'");
}

std::vector<std::string> InputSection::variants() const {
  std::vector<std::string> out;
  for (const InputKey& k : keys_)
    if (k.name == selector_)
      for (const std::string& c : k.choices)
        if (!contains(out, c)) out.push_back(c);
  for (const InputKey& k : keys_)
    for (const std::string& v : k.only)
      if (!contains(out, v)) out.push_back(v);
  return out;
}

std::vector<std::string> InputSection::allowed(const std::string& variant) const {
  if (!variant.empty() && !contains(variants(), variant))
    throw std::logic_error("input schema '" + path_ + "' has no variant '" + variant + "'");
  std::vector<std::string> out;
  for (const InputKey& k : keys_)
    if (k.only.empty() || contains(k.only, variant)) out.push_back(k.name);
  return out;
}

void InputSection::expect_keys(const InputNode& node, const std::string& variant) const {
  const std::vector<std::string> keys = allowed(variant);
  {
    const std::lock_guard<std::mutex> lock(usage_->mutex);
    usage_->accepted.insert(keys.begin(), keys.end());
  }
  node.expect_keys(keys);
  // A text key (title, notes, source, ...) holds one scalar, never a list or a mapping.
  for (const InputKey& k : keys_)
    if (k.value == "text" && node.has(k.name) && !node.at(k.name).is_scalar())
      node.fail(k.name, "expected text (one line or a quoted string); got a " +
                            std::string(node.at(k.name).is_map() ? "mapping" : "list"));
}

std::string InputSection::choice(const InputNode& node, const std::string& name) const {
  const InputKey& k = key(name);
  if (k.choices.empty())
    throw std::logic_error("input schema '" + path_ + "': key '" + name + "' is not a choice");
  return node.choice(name, k.choices);
}

core::Dimension InputSection::dimension(const std::string& name) const {
  const InputKey& k = key(name);
  const std::optional<core::Dimension> d = value_dimension(k.value);
  if (!d)
    throw std::logic_error("input schema '" + path_ + "': key '" + name + "' of value '" + k.value +
                           "' has no dimension");
  return *d;
}

ValueRange InputSection::range(const std::string& name) const {
  const InputKey& k = key(name);
  return ranges_[std::size_t(&k - keys_.data())];
}

int InputSection::read_integer(const InputNode& node, const std::string& name) const {
  const InputKey& k = key(name);
  if (k.value != "integer")
    throw std::logic_error("input schema '" + path_ + "': key '" + name + "' is not an integer");
  const int v = node.integer(name);
  if (!range(name).contains(v))
    node.fail(name, "must be an integer " + k.range + "; got " + node.text(name));
  return v;
}

int InputSection::read_integer_or(const InputNode& node, const std::string& name,
                                  int absent) const {
  return node.has(name) ? read_integer(node, name) : absent;
}

double InputSection::read(const InputNode& node, const std::string& name) const {
  return read_in(node, name, range(name));
}

double InputSection::read_in(const InputNode& node, const std::string& name,
                             const ValueRange& r) const {
  const core::Dimension d = dimension(name);
  if (d == core::dim::dimensionless)
    return node.number_in(name, r.lo, r.hi, r.lo_inclusive, r.hi_inclusive);
  return node.quantity_in(name, d, r.lo, r.hi, r.lo_inclusive, r.hi_inclusive);
}

double InputSection::read_or(const InputNode& node, const std::string& name, double absent) const {
  return node.has(name) ? read(node, name) : absent;
}

std::optional<double> InputSection::read_optional(const InputNode& node,
                                                  const std::string& name) const {
  if (!node.has(name)) return std::nullopt;
  return read(node, name);
}

std::vector<std::string> InputSection::never_accepted() const {
  const std::lock_guard<std::mutex> lock(usage_->mutex);
  std::vector<std::string> out;
  for (const InputKey& k : keys_)
    if (!usage_->accepted.count(k.name)) out.push_back(k.name);
  return out;
}

void InputSection::reset_usage() const {
  const std::lock_guard<std::mutex> lock(usage_->mutex);
  usage_->accepted.clear();
}

InputSchema::InputSchema(std::string id, std::string title, std::string intro,
                         std::vector<InputSection> sections)
    : id_(std::move(id)),
      title_(std::move(title)),
      intro_(std::move(intro)),
      sections_(std::move(sections)) {
  std::set<std::string> paths;
  for (const InputSection& s : sections_)
    if (!paths.insert(s.path()).second)
      throw std::logic_error("input schema '" + id_ + "': section '" + s.path() +
                             "' declared twice");
}

const InputSection& InputSchema::section(const std::string& path) const {
  for (const InputSection& s : sections_)
    if (s.path() == path) return s;
  throw std::logic_error("input schema '" + id_ + "' has no section '" + path + "'");
}

std::string InputSchema::markdown() const {
  std::ostringstream md;
  md << "### " << title_ << "\n\n";
  if (!intro_.empty()) md << intro_ << "\n\n";
  md << "| key | with | value | default | meaning |\n|---|---|---|---|---|\n";
  std::vector<std::string> notes;
  for (const InputSection& s : sections_) {
    const std::string prefix = s.path().empty() ? "" : s.path() + ".";
    for (const InputKey& k : s.keys()) {
      std::string with;
      if (!k.only.empty()) {
        const std::string prefix = s.selector().empty() ? "" : s.selector() + ": ";
        // Most variants: name the few that do not take the key.
        std::vector<std::string> others;
        for (const std::string& v : s.variants())
          if (!contains(k.only, v)) others.push_back(v);
        with = others.size() < k.only.size() && !others.empty()
                   ? "all but " + code_list(others, prefix)
                   : code_list(k.only, prefix);
      }
      const std::string value = k.choices.empty() ? k.value : code_list(k.choices);
      const std::string meaning =
          k.range.empty() ? k.meaning : k.meaning + (k.meaning.empty() ? "" : ", ") + k.range;
      md << "| `" << cell(prefix + k.name) << "` | " << cell(with) << " | " << cell(value) << " | "
         << cell(k.need) << " | " << cell(meaning) << " |\n";
    }
    if (!s.note().empty())
      notes.push_back((s.path().empty() ? std::string("The file") : "`" + s.path() + "`") + ": " +
                      s.note());
  }
  if (!notes.empty()) {
    md << "\n";
    for (const std::string& n : notes) md << "- " << n << "\n";
  }
  return md.str();
}

}  // namespace aspi::io
