// Unit tests of io/vtu_writer.hpp: the VTU and PVD texts parse back as well-formed XML with the
// expected point count, cells and array names (ParaView itself is not run).
#include "io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace aspi::io {
namespace {

/// One element of a parsed XML document.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<Element> children;
};

/// A small strict XML parser (declaration, elements, attributes in double quotes, text):
/// enough to prove the writer's output well formed. Throws std::runtime_error otherwise.
class Xml {
 public:
  explicit Xml(const std::string& s) : s_(s) {}
  Element parse() {
    skip_space();
    if (s_.compare(at_, 5, "<?xml") == 0) at_ = s_.find("?>", at_) + 2;
    skip_space();
    Element root = element();
    skip_space();
    if (at_ != s_.size()) throw std::runtime_error("content after the root element");
    return root;
  }

 private:
  void skip_space() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
  }
  std::string name() {
    const std::size_t b = at_;
    while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) || s_[at_] == '_'))
      ++at_;
    if (b == at_) throw std::runtime_error("name expected at " + std::to_string(at_));
    return s_.substr(b, at_ - b);
  }
  void expect(char c) {
    if (at_ >= s_.size() || s_[at_] != c)
      throw std::runtime_error(std::string("'") + c + "' expected at " + std::to_string(at_));
    ++at_;
  }
  Element element() {
    Element e;
    expect('<');
    e.name = name();
    for (;;) {
      skip_space();
      if (s_[at_] == '/') {
        ++at_;
        expect('>');
        return e;
      }
      if (s_[at_] == '>') {
        ++at_;
        break;
      }
      const std::string key = name();
      expect('=');
      expect('"');
      const std::size_t end = s_.find('"', at_);
      if (end == std::string::npos) throw std::runtime_error("unterminated attribute");
      if (!e.attributes.emplace(key, s_.substr(at_, end - at_)).second)
        throw std::runtime_error("duplicate attribute " + key);
      at_ = end + 1;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', at_);
      if (lt == std::string::npos) throw std::runtime_error("unclosed <" + e.name + ">");
      e.text += s_.substr(at_, lt - at_);
      at_ = lt;
      if (s_.compare(at_, 2, "</") == 0) {
        at_ += 2;
        if (name() != e.name) throw std::runtime_error("mismatched </...> for " + e.name);
        expect('>');
        return e;
      }
      e.children.push_back(element());
    }
  }
  const std::string& s_;
  std::size_t at_ = 0;
};

const Element& child(const Element& e, const std::string& name) {
  for (const Element& c : e.children)
    if (c.name == name) return c;
  throw std::runtime_error("no <" + name + "> in <" + e.name + ">");
}

std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

TEST(VtuWriter, PolylineParsesBackWithPointsCellsAndArrays) {
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {6, 0, 0}};
  std::vector<VtuArray> data = {
      {"displacement_m", 3, {0, 0, 0, 1e-3, 0, 0, 2e-3, 0, 0, 3e-3, 1e-4, -2e-5}},
      {"axial_force_kN", 1, {-1.5, -2.5, -2.5, -1.5}},
  };
  const std::string vtu = vtu_polyline(points, data, "displacement_m");
  const Element root = Xml(vtu).parse();
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attributes.at("type"), "UnstructuredGrid");
  const Element& piece = child(child(root, "UnstructuredGrid"), "Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "4");
  EXPECT_EQ(piece.attributes.at("NumberOfCells"), "3");
  const Element& pd = child(piece, "PointData");
  EXPECT_EQ(pd.attributes.at("Vectors"), "displacement_m");
  ASSERT_EQ(pd.children.size(), 2u);
  EXPECT_EQ(pd.children[0].attributes.at("Name"), "displacement_m");
  EXPECT_EQ(pd.children[0].attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(numbers(pd.children[0].text).size(), 12u);
  EXPECT_EQ(pd.children[1].attributes.at("Name"), "axial_force_kN");
  EXPECT_EQ(numbers(pd.children[1].text), (std::vector<double>{-1.5, -2.5, -2.5, -1.5}));
  const std::vector<double> xyz = numbers(child(child(piece, "Points"), "DataArray").text);
  ASSERT_EQ(xyz.size(), 12u);
  EXPECT_EQ(xyz[9], 6.0);
  const Element& cells = child(piece, "Cells");
  ASSERT_EQ(cells.children.size(), 3u);
  EXPECT_EQ(numbers(cells.children[0].text), (std::vector<double>{0, 1, 1, 2, 2, 3}));
  EXPECT_EQ(numbers(cells.children[1].text), (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(numbers(cells.children[2].text), (std::vector<double>{3, 3, 3}));
}

TEST(VtuWriter, PointSetHasThePointsAndArraysButNoCells) {
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {1e-3, 2e-3, 3e-3}, {4, 5, 6}};
  const std::string vtu = vtu_points(
      points, {{"radius", 1, {1e-3, 2e-3, 1.5e-3}}, {"velocity", 3, std::vector<double>(9, 0.5)}},
      "velocity");
  const Element root = Xml(vtu).parse();
  const Element& piece = child(child(root, "UnstructuredGrid"), "Piece");
  EXPECT_EQ(piece.attributes.at("NumberOfPoints"), "3");
  EXPECT_EQ(piece.attributes.at("NumberOfCells"), "0");
  const Element& pd = child(piece, "PointData");
  EXPECT_EQ(pd.attributes.at("Vectors"), "velocity");
  EXPECT_EQ(numbers(pd.children[0].text), (std::vector<double>{1e-3, 2e-3, 1.5e-3}));
  EXPECT_EQ(numbers(child(child(piece, "Points"), "DataArray").text)[4], 2e-3);
  for (const Element& a : child(piece, "Cells").children) EXPECT_TRUE(numbers(a.text).empty());
  EXPECT_THROW(vtu_points(points, {{"r", 1, {1.0}}}), std::invalid_argument);
}

TEST(VtuWriter, BadArraysAreRejected) {
  const std::vector<std::array<double, 3>> points = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(vtu_polyline(points, {{"a", 1, {1.0}}}), std::invalid_argument);
  EXPECT_THROW(vtu_polyline(points, {{"a", 1, {1.0, 2.0}}, {"a", 1, {1.0, 2.0}}}),
               std::invalid_argument);
  EXPECT_THROW(vtu_polyline(points, {{"a", 1, {1.0, std::nan("")}}}), core::ComputationError);
}

TEST(VtuWriter, PvdListsEveryDatasetWithItsTime) {
  const std::string pvd = pvd_collection({{1, "vtu/step_000001.vtu"}, {25, "vtu/step_000025.vtu"}});
  const Element root = Xml(pvd).parse();
  EXPECT_EQ(root.attributes.at("type"), "Collection");
  const Element& c = child(root, "Collection");
  ASSERT_EQ(c.children.size(), 2u);
  EXPECT_EQ(c.children[1].name, "DataSet");
  EXPECT_EQ(c.children[1].attributes.at("timestep"), "25");
  EXPECT_EQ(c.children[1].attributes.at("file"), "vtu/step_000025.vtu");
}

}  // namespace
}  // namespace aspi::io
