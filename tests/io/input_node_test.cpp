// Unit tests of io/input_node.hpp: typed readers, located errors, includes and sequences.
#include "io/input_node.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace aspi::io {
namespace {

namespace fs = std::filesystem;
using core::InputError;
namespace dim = core::dim;

// Runs `action`, expects an InputError and returns it.
template <typename Action>
InputError expect_input_error(Action action) {
  try {
    action();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError(core::SourceLocation{}, "", "");
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const char* const kCase =
    "kind: direct_shear\n"             // 1
    "title: Dense sand\n"              // 2
    "interface:\n"                     // 3
    "  delta_peak: 38 deg\n"           // 4
    "  phi_cv: 32\n"                   // 5
    "  sigma_n: 34 kPa\n"              // 6
    "  nothing:\n"                     // 7
    "  ratio: 0.3 m\n"                 // 8
    "steps: 200\n"                     // 9
    "fraction: 0.4\n"                  // 10
    "cns: yes\n"                       // 11
    "mode: cnl\n"                      // 12
    "friction: 95 deg\n"               // 13
    "amplitudes: [1 mm, 2.5 mm, 4]\n"  // 14
    "soil: ../models/sand.yaml\n";     // 15

InputNode load_case() { return InputNode::from_string(kCase, "cases/case.yaml"); }

TEST(InputNode, ReadsTypedValuesInSi) {
  const InputNode root = load_case();
  const InputNode interface = root.at("interface");
  EXPECT_DOUBLE_EQ(interface.quantity("delta_peak", dim::angle), 38.0 * core::pi / 180.0);
  EXPECT_DOUBLE_EQ(interface.quantity("sigma_n", dim::pressure), 34e3);
  EXPECT_DOUBLE_EQ(root.number("fraction"), 0.4);
  EXPECT_EQ(root.integer("steps"), 200);
  EXPECT_TRUE(root.boolean("cns"));
  EXPECT_EQ(root.text("title"), "Dense sand");
  EXPECT_EQ(root.choice("mode", {"cnl", "cns"}), "cnl");
  EXPECT_EQ(interface.key_path(), "interface");
  EXPECT_EQ(root.key_path(), "");
  EXPECT_EQ(root.file(), fs::path("cases/case.yaml"));
}

TEST(InputNode, DefaultsForAbsentAndNullKeys) {
  const InputNode root = load_case();
  const InputNode interface = root.at("interface");
  EXPECT_FALSE(interface.has("nothing"));
  EXPECT_FALSE(interface.has("absent"));
  EXPECT_TRUE(interface.has("sigma_n"));
  EXPECT_FALSE(interface.find("nothing").has_value());
  EXPECT_TRUE(interface.find("sigma_n").has_value());
  EXPECT_DOUBLE_EQ(interface.quantity_or("nothing", dim::pressure, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(interface.quantity_or("sigma_n", dim::pressure, 1.0), 34e3);
  EXPECT_DOUBLE_EQ(root.number_or("absent", 2.0), 2.0);
  EXPECT_EQ(root.integer_or("absent", 3), 3);
  EXPECT_FALSE(root.boolean_or("absent", false));
  EXPECT_EQ(root.text_or("absent", "x"), "x");
  EXPECT_EQ(root.text_or("title", "x"), "Dense sand");
}

TEST(InputNode, BareNumberForDimensionalKeyNamesEverything) {
  const InputNode interface = load_case().at("interface");
  const InputError e = expect_input_error([&] { interface.quantity("phi_cv", dim::angle); });
  EXPECT_EQ(e.location().file, "cases/case.yaml");
  EXPECT_EQ(e.location().line, 5);
  EXPECT_EQ(e.location().column, 11);
  EXPECT_EQ(e.key(), "interface.phi_cv");
  EXPECT_STREQ(e.what(),
               "cases/case.yaml:5:11: key 'interface.phi_cv': expected an angle (rad), e.g. "
               "\"38 deg\"; got bare number \"32\"");
}

TEST(InputNode, WrongDimensionIsLocated) {
  const InputNode interface = load_case().at("interface");
  const InputError e = expect_input_error([&] { interface.quantity("sigma_n", dim::length); });
  EXPECT_EQ(e.location().line, 6);
  EXPECT_TRUE(contains(e.message(), "length (m)")) << e.what();
  EXPECT_TRUE(contains(e.message(), "pressure (Pa)")) << e.what();
}

TEST(InputNode, UnitOnDimensionlessKeyIsAnError) {
  const InputNode interface = load_case().at("interface");
  const InputError e = expect_input_error([&] { interface.number("ratio"); });
  EXPECT_EQ(e.location().line, 8);
  EXPECT_EQ(e.key(), "interface.ratio");
  EXPECT_TRUE(contains(e.message(), "dimensionless key, give a plain number")) << e.what();
  EXPECT_TRUE(
      contains(expect_input_error([&] { load_case().number("title"); }).message(), "plain"));
}

TEST(InputNode, MissingKeyNamesKeyAndParentLocation) {
  const InputNode interface = load_case().at("interface");
  const InputError e = expect_input_error([&] { interface.quantity("k_n", dim::pressure); });
  EXPECT_EQ(e.key(), "interface.k_n");
  EXPECT_EQ(e.location().line, 4);  // the mapping under interface: starts at line 4
  EXPECT_TRUE(contains(e.message(), "missing required key 'k_n'")) << e.what();
  const InputError null_value = expect_input_error([&] { interface.text("nothing"); });
  EXPECT_EQ(null_value.location().line, 7);
  EXPECT_TRUE(contains(null_value.message(), "no value")) << null_value.what();
  const InputError root_missing = expect_input_error([&] { load_case().at("pipeline"); });
  EXPECT_EQ(root_missing.location().line, 1);
  EXPECT_EQ(root_missing.key(), "pipeline");
}

TEST(InputNode, UnknownKeyWithDidYouMean) {
  const InputNode root = InputNode::from_string("interface:\n  delta_peek: 38 deg\n", "case.yaml");
  const InputError e = expect_input_error([&] {
    root.at("interface").expect_keys({"delta_peak", "phi_cv"});
  });
  EXPECT_STREQ(e.what(),
               "case.yaml:2:3: key 'interface.delta_peek': unknown key 'delta_peek' (did you "
               "mean 'delta_peak'?)");
  const InputError far = expect_input_error([&] { root.expect_keys({"kind", "title"}); });
  EXPECT_TRUE(contains(far.message(), "allowed keys: kind, title")) << far.what();
  EXPECT_NO_THROW(root.expect_keys({"interface"}));
}

TEST(InputNode, RangeErrorsShowTheUserUnit) {
  const InputNode root = load_case();
  const InputError e = expect_input_error(
      [&] { root.quantity_in("friction", dim::angle, 0.0, core::pi / 2.0, true, false); });
  EXPECT_EQ(e.location().line, 13);
  EXPECT_EQ(e.key(), "friction");
  EXPECT_EQ(e.message(), "must be in [0, 90) deg; got 95 deg");
  EXPECT_DOUBLE_EQ(root.quantity_in("friction", dim::angle, 0.0, core::pi),
                   95.0 * core::pi / 180.0);

  const InputError n =
      expect_input_error([&] { root.number_in("fraction", 0.0, 0.4, true, false); });
  EXPECT_EQ(n.message(), "must be in [0, 0.4); got 0.4");
  EXPECT_DOUBLE_EQ(root.number_in("fraction", 0.0, 0.4), 0.4);

  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(expect_input_error([&] { root.number_in("fraction", 1.0, inf, false); }).message(),
            "must be > 1; got 0.4");
  const InputNode interface = root.at("interface");
  EXPECT_EQ(expect_input_error([&] {
              interface.quantity_in("sigma_n", dim::pressure, -inf, 10e3);
            }).message(),
            "must be <= 10 kPa; got 34 kPa");
}

TEST(InputNode, RangeErrorForTemperatures) {
  const InputNode root = InputNode::from_string("t: 120 degC\ndt: 80 degC\n", "t.yaml");
  EXPECT_EQ(expect_input_error([&] {
              root.quantity_in("t", dim::temperature, 273.15, 373.15);
            }).message(),
            "must be in [0, 100] degC; got 120 degC");
  EXPECT_EQ(expect_input_error([&] {
              root.quantity_in("dt", dim::temperature_difference, 0.0, 50.0);
            }).message(),
            "must be in [0, 50] degC; got 80 degC");
  EXPECT_DOUBLE_EQ(root.quantity("dt", dim::temperature_difference), 80.0);
  EXPECT_DOUBLE_EQ(root.quantity("t", dim::temperature), 393.15);
}

TEST(InputNode, IntegerBooleanChoiceErrors) {
  const InputNode root = load_case();
  EXPECT_TRUE(contains(expect_input_error([&] { root.integer("fraction"); }).message(),
                       "expected an integer"));
  EXPECT_TRUE(
      contains(expect_input_error([&] { root.boolean("title"); }).message(), "true or false"));
  const InputError c = expect_input_error([&] { root.choice("mode", {"cnl_", "cns"}); });
  EXPECT_EQ(c.location().line, 12);
  EXPECT_TRUE(contains(c.message(), "must be one of 'cnl_', 'cns'; got 'cnl'")) << c.what();
  EXPECT_TRUE(contains(c.message(), "did you mean 'cnl_'")) << c.what();
  EXPECT_TRUE(contains(expect_input_error([&] { root.text("interface"); }).message(), "a mapping"));
}

TEST(InputNode, MalformedYamlGivesLineAndColumn) {
  const InputError e =
      expect_input_error([] { InputNode::from_string("a: 1\n b: 2\n", "bad.yaml"); });
  EXPECT_EQ(e.location().file, "bad.yaml");
  EXPECT_EQ(e.location().line, 2);
  EXPECT_EQ(e.location().column, 3);
  EXPECT_TRUE(contains(e.what(), "bad.yaml:2:3: malformed YAML")) << e.what();

  const InputError flow =
      expect_input_error([] { InputNode::from_string("a: 1\nb: [1, 2\n", "flow.yaml"); });
  EXPECT_GE(flow.location().line, 2);
  EXPECT_GT(flow.location().column, 0);
}

TEST(InputNode, DuplicateKeyIsAnError) {
  const InputError e =
      expect_input_error([] { InputNode::from_string("a: 1\nb:\n  c: 1\n  c: 2\n", "d.yaml"); });
  EXPECT_EQ(e.location().line, 4);
  EXPECT_EQ(e.location().column, 3);
  EXPECT_TRUE(contains(e.message(), "duplicate key")) << e.what();
}

TEST(InputNode, SequencesAndKeys) {
  const InputNode root = load_case();
  const InputNode amplitudes = root.at("amplitudes");
  EXPECT_TRUE(amplitudes.is_sequence());
  EXPECT_FALSE(amplitudes.is_map());
  EXPECT_EQ(amplitudes.size(), 3u);
  EXPECT_DOUBLE_EQ(amplitudes[1].as_quantity(dim::length), 2.5e-3);
  EXPECT_EQ(amplitudes[1].key_path(), "amplitudes[1]");
  EXPECT_EQ(amplitudes[0].as_text(), "1 mm");
  EXPECT_DOUBLE_EQ(amplitudes[2].as_number(), 4.0);
  const InputError e = expect_input_error([&] { root.quantity_list("amplitudes", dim::length); });
  EXPECT_EQ(e.key(), "amplitudes[2]");
  EXPECT_EQ(e.location().line, 14);
  EXPECT_EQ(e.location().column, 28);
  EXPECT_THROW(amplitudes[3], InputError);
  EXPECT_EQ(root.at("interface").keys(),
            (std::vector<std::string>{"delta_peak", "phi_cv", "sigma_n", "nothing", "ratio"}));
  EXPECT_TRUE(root.is_map());
  const InputNode list = InputNode::from_string("d: [1 mm, 2 m]\n", "l.yaml");
  EXPECT_EQ(list.quantity_list("d", dim::length), (std::vector<double>{1e-3, 2.0}));
  EXPECT_THROW(load_case().quantity_list("title", dim::length), InputError);
}

TEST(InputNode, FailAndLocation) {
  const InputNode interface = load_case().at("interface");
  const core::SourceLocation at = interface.location("sigma_n");
  EXPECT_EQ(at.line, 6);
  EXPECT_EQ(at.column, 12);
  const InputError e = expect_input_error([&] { interface.fail("sigma_n", "too large"); });
  EXPECT_STREQ(e.what(), "cases/case.yaml:6:12: key 'interface.sigma_n': too large");
  const InputError own = expect_input_error([&] { interface.fail("", "bad block"); });
  EXPECT_EQ(own.key(), "interface");
  EXPECT_EQ(own.location().line, 4);
}

TEST(InputNode, CopiesDoNotAliasTheTree) {
  const InputNode root = load_case();
  InputNode node = root.at("interface");
  node = root.at("title");  // must not overwrite the interface mapping in the shared tree
  EXPECT_EQ(node.as_text(), "Dense sand");
  EXPECT_TRUE(root.at("interface").is_map());
  std::optional<InputNode> maybe = root.find("mode");
  maybe = root.find("kind");
  EXPECT_EQ(root.text("mode"), "cnl");
  EXPECT_EQ(maybe->as_text(), "direct_shear");
}

// A scratch directory removed at the end of each test.
class InputNodeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    dir_ = fs::temp_directory_path() / ("aspi_input_node_" + std::to_string(random()));
    fs::create_directories(dir_ / "cases");
    fs::create_directories(dir_ / "models");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& relative, const std::string& text) {
    std::ofstream(dir_ / relative) << text;
  }
  fs::path dir_;
};

TEST_F(InputNodeFiles, LoadFileAndMissingFile) {
  write("cases/a.yaml", "x: 2 m\n");
  const InputNode root = InputNode::load_file(dir_ / "cases/a.yaml");
  EXPECT_DOUBLE_EQ(root.quantity("x", dim::length), 2.0);
  const InputError e = expect_input_error([&] { InputNode::load_file(dir_ / "nope.yaml"); });
  EXPECT_EQ(e.location().file, (dir_ / "nope.yaml").string());
  EXPECT_TRUE(contains(e.message(), "no such file")) << e.what();
  write("cases/bad.yaml", "a: [1\n");
  EXPECT_EQ(
      expect_input_error([&] { InputNode::load_file(dir_ / "cases/bad.yaml"); }).location().file,
      (dir_ / "cases/bad.yaml").string());
}

TEST_F(InputNodeFiles, RelativePathsResolveAgainstTheFile) {
  write("cases/a.yaml", "soil: ../models/sand.yaml\nabs: /etc/x.yaml\n");
  const InputNode root = InputNode::load_file(dir_ / "cases/a.yaml");
  EXPECT_EQ(root.path("soil"), (dir_ / "models/sand.yaml").lexically_normal());
  EXPECT_EQ(root.path("abs"), fs::path("/etc/x.yaml"));
  EXPECT_EQ(load_case().path("soil"), fs::path("models/sand.yaml"));
}

TEST_F(InputNodeFiles, IncludeOrInline) {
  write("models/sand.yaml", "phi: 38\ngamma: 17 kN/m^3\n");
  write("cases/a.yaml",
        "soil: ../models/sand.yaml\n"
        "inline_soil:\n  gamma: 16 kN/m^3\n"
        "missing: ../models/none.yaml\n"
        "number: [1, 2]\n");
  const InputNode root = InputNode::load_file(dir_ / "cases/a.yaml");
  const InputNode soil = root.include_or_inline("soil");
  EXPECT_DOUBLE_EQ(soil.quantity("gamma", dim::unit_weight), 17e3);
  EXPECT_EQ(soil.key_path(), "soil");
  EXPECT_EQ(soil.file(), (dir_ / "models/sand.yaml").lexically_normal());
  // Errors in the included file point into it, with the full key path.
  const InputError e = expect_input_error([&] { soil.quantity("phi", dim::angle); });
  EXPECT_EQ(e.location().file, (dir_ / "models/sand.yaml").lexically_normal().string());
  EXPECT_EQ(e.location().line, 1);
  EXPECT_EQ(e.key(), "soil.phi");
  EXPECT_DOUBLE_EQ(root.include_or_inline("inline_soil").quantity("gamma", dim::unit_weight), 16e3);
  const InputError missing = expect_input_error([&] { root.include_or_inline("missing"); });
  EXPECT_EQ(missing.location().line, 4);
  EXPECT_TRUE(contains(missing.message(), "not found")) << missing.what();
  EXPECT_THROW(root.include_or_inline("number"), InputError);
}

// Every file a tree is read from is listed with its text: the root first, then each file read
// by include_or_inline, nested includes too, whichever node of the tree included it; inline
// mappings are not files.
TEST_F(InputNodeFiles, SourceFilesAreListedWithTheirText) {
  write("models/grain.yaml", "d50: 0.5 mm\n");
  write("models/sand.yaml", "grain: grain.yaml\nphi: 38\n");
  const std::string case_text = "zones:\n  - soil: ../models/sand.yaml\ninline_soil: {phi: 30}\n";
  write("cases/a.yaml", case_text);
  const InputNode root = InputNode::load_file(dir_ / "cases/a.yaml");
  ASSERT_EQ(root.sources().size(), 1u);
  EXPECT_EQ(root.sources()[0].file, dir_ / "cases/a.yaml");
  EXPECT_EQ(root.sources()[0].text, case_text);
  const InputNode sand = root.at("zones")[0].include_or_inline("soil");
  sand.include_or_inline("grain");
  root.include_or_inline("inline_soil");
  const auto& files = root.sources();
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[1].file, (dir_ / "models/sand.yaml").lexically_normal());
  EXPECT_EQ(files[1].text, "grain: grain.yaml\nphi: 38\n");
  EXPECT_EQ(files[2].file, (dir_ / "models/grain.yaml").lexically_normal());
  EXPECT_EQ(files[2].text, "d50: 0.5 mm\n");
  EXPECT_EQ(&sand.sources(), &files);  // one list for the whole tree
  const InputNode text = InputNode::from_string("a: 1\n", "pseudo.yaml");
  ASSERT_EQ(text.sources().size(), 1u);
  EXPECT_EQ(text.sources()[0].file, "pseudo.yaml");
  EXPECT_EQ(text.sources()[0].text, "a: 1\n");
}

}  // namespace
}  // namespace aspi::io
