// The repository carries its own references: no source, case, model or document names a file
// outside it, and no comment names a tracker's issue or a work session.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kRoot(ASPI_SOURCE_DIR);

// The forbidden texts, assembled so that this file does not contain them itself.
const std::string kOutsideDocs = std::string("science") + ".md";
const std::vector<std::string> kOutsidePaths = {std::string("..") + "/shared",
                                                std::string("/work") + "/shared"};
// A tracker reference: the word issue or session, a space or a hash, a number (a folder name
// such as issue4_study is a path, not a reference). In a comment, or anywhere in a document.
const std::regex kTracker(std::string("\\b(issue|session)s?(\\s+#?|\\s*#)\\s*[0-9]"),
                          std::regex::icase);

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

enum class Syntax { cpp, hash, prose };

/// How comments are written in a file; nullopt-like `prose` for documents (all text counts).
Syntax syntax_of(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".cpp" || ext == ".hpp" || ext == ".h" || ext == ".c") return Syntax::cpp;
  if (ext == ".md") return Syntax::prose;
  return Syntax::hash;  // YAML, CMake, shell, Python, presets: '#' comments
}

/// The comment text of `text` (one string per line, "" where a line has none): `//` and `/* */`
/// outside string and character literals for C++, `#` outside quotes for the others, every line
/// for documents.
std::vector<std::string> comments(const std::string& text, Syntax syntax) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  bool block = false;
  while (std::getline(in, line)) {
    if (syntax == Syntax::prose) {
      out.push_back(line);
      continue;
    }
    std::string comment;
    char quote = 0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (block) {
        if (c == '*' && i + 1 < line.size() && line[i + 1] == '/') {
          block = false;
          ++i;
        } else {
          comment += c;
        }
        continue;
      }
      if (quote) {
        if (c == '\\')
          ++i;
        else if (c == quote)
          quote = 0;
        continue;
      }
      if (syntax == Syntax::cpp) {
        if (c == '"' ||
            (c == '\'' && i > 0 && !std::isalnum(static_cast<unsigned char>(line[i - 1]))))
          quote = c;
        else if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') {
          comment += line.substr(i + 2);
          break;
        } else if (c == '/' && i + 1 < line.size() && line[i + 1] == '*') {
          block = true;
          ++i;
        }
      } else {
        if (c == '"' || c == '\'')
          quote = c;
        else if (c == '#') {
          comment += line.substr(i + 1);
          break;
        }
      }
    }
    out.push_back(comment);
  }
  return out;
}

bool text_file(const std::string& text) { return text.find('\0') == std::string::npos; }

/// Source, build, case, model, script and document files of the repository; the stored DEM
/// results (dem_reference/results/, records of past runs with the names their folders were given
/// then) only where `with_results`.
std::vector<fs::path> repository_files(bool with_results) {
  std::vector<fs::path> files;
  for (const char* top : {"README.md", "CMakeLists.txt", "CMakePresets.json"})
    files.push_back(kRoot / top);
  for (const char* dir :
       {"src", "dem_reference", "tests", "cases", "models", "scripts", "docs", "cmake", ".ci"}) {
    if (!fs::exists(kRoot / dir)) continue;
    for (auto it = fs::recursive_directory_iterator(kRoot / dir);
         it != fs::recursive_directory_iterator(); ++it) {
      if (!with_results && it->is_directory() &&
          it->path() == kRoot / "dem_reference" / "results") {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file()) files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(RepositoryText, NamesNoFileOutsideTheRepository) {
  std::vector<std::string> found;
  std::size_t scanned = 0;
  for (const fs::path& file : repository_files(true)) {
    const std::string text = read_text(file);
    if (!text_file(text)) continue;
    ++scanned;
    std::istringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      bool bad = line.find(kOutsideDocs) != std::string::npos;
      for (const std::string& p : kOutsidePaths) bad = bad || line.find(p) != std::string::npos;
      if (bad)
        found.push_back(fs::relative(file, kRoot).string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  EXPECT_GT(scanned, 300u);
  std::ostringstream list;
  for (const auto& f : found) list << "  " << f << "\n";
  EXPECT_TRUE(found.empty()) << found.size()
                             << " lines name a file outside the repository; cite the primary "
                                "literature or docs/ instead:\n"
                             << list.str();
}

TEST(RepositoryText, NoCommentNamesAnIssueOrASession) {
  std::vector<std::string> found;
  for (const fs::path& file : repository_files(false)) {
    const std::string text = read_text(file);
    if (!text_file(text)) continue;
    const std::vector<std::string> c = comments(text, syntax_of(file));
    for (std::size_t n = 0; n < c.size(); ++n)
      if (std::regex_search(c[n], kTracker))
        found.push_back(fs::relative(file, kRoot).string() + ":" + std::to_string(n + 1) + ": " +
                        c[n]);
  }
  std::ostringstream list;
  for (const auto& f : found) list << "  " << f << "\n";
  EXPECT_TRUE(found.empty()) << found.size()
                             << " comments name an issue or a session; say the physics or the "
                                "reason instead:\n"
                             << list.str();
}

TEST(RepositoryText, CommentScannerSeesCommentsOnly) {
  const auto cpp =
      comments("int a = 1;  // note\nconst char* s = \"// not\"; /* b\nc */ x\n", Syntax::cpp);
  ASSERT_EQ(cpp.size(), 3u);
  EXPECT_EQ(cpp[0], " note");
  EXPECT_EQ(cpp[1], " b");
  EXPECT_EQ(cpp[2], "c ");
  const auto yaml = comments("title: \"a # b\"  # c\nkey: 1\n", Syntax::hash);
  ASSERT_EQ(yaml.size(), 2u);
  EXPECT_EQ(yaml[0], " c");
  EXPECT_EQ(yaml[1], "");
  EXPECT_TRUE(std::regex_search(std::string("see Issue #12"), kTracker));
  EXPECT_TRUE(std::regex_search(std::string("sessions 4 and 5"), kTracker));
  EXPECT_FALSE(std::regex_search(std::string("issue4_strength_study/"), kTracker));
  EXPECT_FALSE(std::regex_search(std::string("tissue 3"), kTracker));
  EXPECT_FALSE(std::regex_search(std::string("the issue of units"), kTracker));
}

}  // namespace
