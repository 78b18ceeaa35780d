// Bounded reading of aspi-dem case files: stat before open (a FIFO or a device is never opened),
// at most the limit plus one byte read, and a walk of the parsed tree with a node budget.
#include "dem/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

namespace aspi::dem {

namespace {

std::string megabytes(std::uintmax_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g MB", static_cast<double>(bytes) / (1u << 20));
  return text;
}

std::string at(const std::string& path, const YAML::Mark& m) {
  if (m.line < 0) return path;
  return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void check_tree(const YAML::Node& node, const std::string& path, int depth, std::size_t& budget) {
  if (depth > 200) throw InputFileError(at(path, node.Mark()) + ": nested more than 200 levels");
  if (budget == 0)
    throw InputFileError(at(path, node.Mark()) + ": the case stands for more than " +
                         std::to_string(kMaxExpandedNodes) +
                         " values once its aliases (*name) are expanded; write the values out");
  --budget;
  if (node.IsMap()) {
    std::map<std::string, int> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar()) {
        const auto [where, inserted] = seen.emplace(it->first.Scalar(), it->first.Mark().line + 1);
        if (!inserted)
          throw InputFileError(at(path, it->first.Mark()) + ": " + it->first.Scalar() +
                               ": duplicate key (first given at line " +
                               std::to_string(where->second) + ")");
      }
      check_tree(it->second, path, depth + 1, budget);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& element : node) check_tree(element, path, depth + 1, budget);
  }
}

}  // namespace

std::string read_input_file(const std::string& path, std::uintmax_t limit) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputFileError(path + ": cannot open the case file: " + std::strerror(errno));
  std::string what;
  if (S_ISDIR(st.st_mode))
    what = "a directory";
  else if (S_ISFIFO(st.st_mode))
    what = "a FIFO (named pipe)";
  else if (S_ISCHR(st.st_mode))
    what = "a character device (such as /dev/zero or /dev/null)";
  else if (S_ISBLK(st.st_mode))
    what = "a block device";
  else if (S_ISSOCK(st.st_mode))
    what = "a socket";
  else if (!S_ISREG(st.st_mode))
    what = "not a regular file";
  if (!what.empty())
    throw InputFileError(path + ": cannot read the case file: it is " + what +
                         ", not a regular file");
  const std::string too_big =
      "larger than the input size limit of " + megabytes(limit) + " (raise it with --max-input-mb)";
  if (static_cast<std::uintmax_t>(st.st_size) > limit)
    throw InputFileError(path + ": " + megabytes(static_cast<std::uintmax_t>(st.st_size)) + ", " +
                         too_big);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputFileError(path + ": cannot open the case file: " + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) throw InputFileError(path + ": " + too_big);
  }
  if (in.bad()) throw InputFileError(path + ": read error");
  return text;
}

YAML::Node parse_checked_yaml(const std::string& text, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputFileError(at(path, e.mark) + ": YAML syntax: " + e.msg);
  }
  std::size_t budget = kMaxExpandedNodes;
  check_tree(root, path, 0, budget);
  return root;
}

}  // namespace aspi::dem
