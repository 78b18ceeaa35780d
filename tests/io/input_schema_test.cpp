// Unit tests of io/input_schema.hpp: key checks by variant, choices, usage record, Markdown.
#include "io/input_schema.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace aspi::io {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

InputSection spring_section() {
  return InputSection(
      "zones[].axial", "law",
      {
          {"law", "", "required", "the law", {"linear", "bilinear", "cubic"}},
          {"stiffness", "pressure", "required", "k | per length", {}, {"linear", "bilinear"}},
          {"slip", "length", "1 mm", "slip of the plateau", {}, {"bilinear"}},
          {"notes", "text", "none", "free text"},
      },
      "the law picks the keys.");
}

TEST(InputSection, AcceptsTheKeysOfAVariantOnly) {
  const InputSection s = spring_section();
  EXPECT_EQ(s.allowed("linear"), (std::vector<std::string>{"law", "stiffness", "notes"}));
  EXPECT_EQ(s.allowed("bilinear"), (std::vector<std::string>{"law", "stiffness", "slip", "notes"}));
  EXPECT_EQ(s.allowed(""), (std::vector<std::string>{"law", "notes"}));
  EXPECT_EQ(s.variants(), (std::vector<std::string>{"linear", "bilinear", "cubic"}));
  const InputNode ok =
      InputNode::from_string("law: bilinear\nstiffness: 1 kPa\nslip: 2 mm\n", "a.yaml");
  EXPECT_NO_THROW(s.expect_keys(ok, "bilinear"));
  // The same keys in the linear variant: slip is not one of them, reported at its line.
  try {
    s.expect_keys(ok, "linear");
    FAIL() << "slip accepted for law: linear";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.location().line, 3);
    EXPECT_TRUE(contains(e.what(), "slip")) << e.what();
  }
}

TEST(InputSection, UnknownKeyGetsTheReadersMessageWithDidYouMean) {
  const InputSection s = spring_section();
  const InputNode n = InputNode::from_string("law: linear\nstifness: 1 kPa\n", "b.yaml");
  try {
    s.expect_keys(n, "linear");
    FAIL() << "typo accepted";
  } catch (const core::InputError& e) {
    EXPECT_TRUE(contains(e.what(), "b.yaml:2:")) << e.what();
    EXPECT_TRUE(contains(e.what(), "did you mean 'stiffness'")) << e.what();
  }
}

TEST(InputSection, ProgrammingErrorsAreLogicErrors) {
  const InputSection s = spring_section();
  const InputNode n = InputNode::from_string("law: linear\n", "c.yaml");
  EXPECT_THROW(s.expect_keys(n, "quartic"), std::logic_error);  // no such variant
  EXPECT_THROW(s.key("damping"), std::logic_error);
  EXPECT_THROW(s.choice(n, "notes"), std::logic_error);  // not a choice key
  EXPECT_THROW(InputSection("x", "", {{"a", "number", "", ""}, {"a", "text", "", ""}}),
               std::logic_error);
  EXPECT_THROW(InputSchema("k", "K", "", {InputSection("x", "", {}), InputSection("x", "", {})}),
               std::logic_error);
}

TEST(InputSection, ChoiceUsesTheSchemasChoices) {
  const InputSection s = spring_section();
  EXPECT_EQ(s.choice(InputNode::from_string("law: bilinear\n", "d.yaml"), "law"), "bilinear");
  try {
    s.choice(InputNode::from_string("law: bilinaer\n", "d.yaml"), "law");
    FAIL() << "bad choice accepted";
  } catch (const core::InputError& e) {
    EXPECT_TRUE(contains(e.what(), "bilinear")) << e.what();
  }
}

TEST(InputSection, RecordsWhichKeysWereAccepted) {
  const InputSection s = spring_section();
  EXPECT_EQ(s.never_accepted().size(), 4u);
  s.expect_keys(InputNode::from_string("law: linear\n", "e.yaml"), "linear");
  EXPECT_EQ(s.never_accepted(), (std::vector<std::string>{"slip"}));
  // A rejected file still records what the reader allowed: the key list is the reader's.
  EXPECT_THROW(s.expect_keys(InputNode::from_string("law: x\nfoo: 1\n", "e.yaml"), "bilinear"),
               core::InputError);
  EXPECT_TRUE(s.never_accepted().empty());
  s.reset_usage();
  EXPECT_EQ(s.never_accepted().size(), 4u);
}

TEST(InputSchema, MarkdownHasOneRowPerKeyWithFullPaths) {
  const InputSchema schema(
      "springs", "Spring files", "Intro text.",
      {InputSection("", "", {{"zones", "list", "required", "the zones"}}), spring_section()});
  EXPECT_EQ(&schema.section("zones[].axial"), &schema.sections()[1]);
  EXPECT_THROW(schema.section("zones"), std::logic_error);
  const std::string md = schema.markdown();
  EXPECT_EQ(md.rfind("### Spring files\n\nIntro text.\n\n", 0), 0u) << md;
  EXPECT_TRUE(contains(md, "| key | with | value | default | meaning |\n|---|---|---|---|---|\n"));
  EXPECT_TRUE(contains(md, "| `zones` |  | list | required | the zones |\n")) << md;
  EXPECT_TRUE(contains(md, "| `zones[].axial.law` |  | `linear`, `bilinear`, `cubic` | required |"))
      << md;
  // Variant keys name their selector (or, for most variants, the others); a '|' is escaped.
  EXPECT_TRUE(contains(md,
                       "| `zones[].axial.stiffness` | all but `law: cubic` | pressure | "
                       "required | k \\| per length |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| `zones[].axial.slip` | `law: bilinear` | length | 1 mm |")) << md;
  EXPECT_TRUE(contains(md, "\n- `zones[].axial`: the law picks the keys.\n")) << md;
}

InputSection pipe_section() {
  return InputSection(
      "pipe", "",
      {
          {"diameter", "length", "required", "outside diameter D", {}, {}, "in (0, 10 m]"},
          {"poisson_ratio", "number", "required", "nu", {}, {}, "in [0, 0.5)"},
          {"wall", "length", "required", "wall thickness, in (0, D/2)"},
      });
}

/// The message of the InputError that `read` throws ("" when it throws none).
template <typename Read>
std::string error_of(Read read) {
  try {
    read();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InputSection, ReadTakesTheDimensionAndRangeOfTheKey) {
  const InputSection s = pipe_section();
  const InputNode n =
      InputNode::from_string("diameter: 102 mm\npoisson_ratio: 0.3\nwall: 5 mm\n", "p.yaml");
  EXPECT_DOUBLE_EQ(s.read(n, "diameter"), 0.102);
  EXPECT_DOUBLE_EQ(s.read(n, "poisson_ratio"), 0.3);
  EXPECT_DOUBLE_EQ(s.read_in(n, "wall", {0.0, 0.051, false, false}), 0.005);
  EXPECT_EQ(s.dimension("diameter"), core::dim::length);
  EXPECT_EQ(s.range("diameter").hi, 10.0);
  EXPECT_EQ(s.range("wall").hi, std::numeric_limits<double>::infinity());  // none declared
  EXPECT_DOUBLE_EQ(s.read_or(InputNode::from_string("{}", "e.yaml"), "diameter", 0.5), 0.5);
  EXPECT_FALSE(s.read_optional(InputNode::from_string("{}", "e.yaml"), "diameter"));
}

TEST(InputSection, ReadReportsTheRangeAsTheNodesReadersDo) {
  const InputSection s = pipe_section();
  const InputNode n =
      InputNode::from_string("diameter: 12000 mm\npoisson_ratio: 0.5\nwall: 3\n", "q.yaml");
  // The same message as InputNode::quantity_in / number_in with those bounds: file, line,
  // column, key, the range in the user's unit and the value.
  const std::string big = error_of([&] { s.read(n, "diameter"); });
  EXPECT_EQ(big, error_of([&] { n.quantity_in("diameter", core::dim::length, 0, 10, false); }));
  EXPECT_TRUE(contains(big, "q.yaml:1:")) << big;
  EXPECT_TRUE(contains(big, "must be in (0, 10000] mm; got 12000 mm")) << big;
  const std::string nu = error_of([&] { s.read(n, "poisson_ratio"); });
  EXPECT_TRUE(contains(nu, "q.yaml:2:")) << nu;
  EXPECT_TRUE(contains(nu, "must be in [0, 0.5); got 0.5")) << nu;
  EXPECT_TRUE(contains(error_of([&] { s.read(n, "wall"); }), "length")) << "a bare number";
}

TEST(InputSection, WholeNumbersTakeTheirRangeFromTheSchema) {
  const InputSection s("loads.stages[]", "",
                       {{"steps", "integer", "10", "load increments", {}, {}, "in [1, 100000]"},
                        {"hold", "integer", "0", "hold increments", {}, {}, ">= 0"},
                        {"name", "text", "none", "name"}});
  const InputNode n = InputNode::from_string("steps: 0\nhold: 3\nname: x\nbig: 2.5\n", "s.yaml");
  EXPECT_EQ(s.read_integer(n, "hold"), 3);
  EXPECT_EQ(s.read_integer_or(InputNode::from_string("{}", "e.yaml"), "steps", 10), 10);
  const std::string low = error_of([&] { s.read_integer(n, "steps"); });
  EXPECT_TRUE(contains(low, "s.yaml:1:")) << low;
  EXPECT_TRUE(contains(low, "steps")) << low;
  EXPECT_TRUE(contains(low, "must be an integer in [1, 100000]; got 0")) << low;
  EXPECT_THROW(s.read_integer(n, "name"), std::logic_error);  // not an integer key
  const InputSection t("x", "", {{"big", "integer", "1", "", {}, {}, ">= 1"}});
  EXPECT_TRUE(contains(error_of([&] { t.read_integer(n, "big"); }), "expected an integer"));
}

TEST(InputSection, RangesAreCheckedWhenTheSchemaIsBuilt) {
  // A range on a key whose value is no dimension, or a range that does not read.
  EXPECT_THROW(InputSection("x", "", {{"title", "text", "", "", {}, {}, "> 0"}}), std::logic_error);
  EXPECT_THROW(InputSection("x", "", {{"d", "length", "", "", {}, {}, "in (0, 10]"}}),
               std::logic_error);
  EXPECT_THROW(pipe_section().dimension("nope"), std::logic_error);
  // A value with alternatives has the dimension of its first.
  EXPECT_EQ(value_dimension("number or `auto`"), core::dim::dimensionless);
  EXPECT_EQ(value_dimension("angle, `fixed` or `free`"), core::dim::angle);
  EXPECT_EQ(value_dimension("length (table: list)"), core::dim::length);
  EXPECT_FALSE(value_dimension("path or mapping"));
  EXPECT_FALSE(value_dimension("integer"));
  EXPECT_NO_THROW(InputSection("x", "", {{"n", "integer", "", "", {}, {}, "in [1, 50]"}}));
  EXPECT_THROW(InputSection("x", "", {{"t", "text", "", ""}}).dimension("t"), std::logic_error);
}

TEST(InputSchema, MarkdownShowsTheRangeAfterTheMeaning) {
  const InputSchema schema("pipes", "Pipes", "", {pipe_section()});
  const std::string md = schema.markdown();
  EXPECT_TRUE(contains(md,
                       "| `pipe.diameter` |  | length | required | outside diameter D, in (0, "
                       "10 m] |\n"))
      << md;
  EXPECT_TRUE(contains(md, "| `pipe.wall` |  | length | required | wall thickness, in (0, D/2) |"))
      << md;
}

}  // namespace
}  // namespace aspi::io
