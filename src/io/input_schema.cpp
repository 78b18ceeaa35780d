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

}  // namespace

InputSection::InputSection(std::string path, std::string selector, std::vector<InputKey> keys,
                           std::string note)
    : path_(std::move(path)),
      selector_(std::move(selector)),
      note_(std::move(note)),
      keys_(std::move(keys)),
      usage_(std::make_shared<Usage>()) {
  std::set<std::string> names;
  for (const InputKey& k : keys_)
    if (!names.insert(k.name).second)
      throw std::logic_error("input schema '" + path_ + "': key '" + k.name + "' declared twice");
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
      md << "| `" << cell(prefix + k.name) << "` | " << cell(with) << " | " << cell(value) << " | "
         << cell(k.need) << " | " << cell(k.meaning) << " |\n";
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
