// Case-file validation against a schema: every error found and located,
// defaults filled, overrides applied, docs generated.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/case_file.hpp"
#include "config/schema.hpp"

namespace gs::config {
namespace {

// A small schema with every type, a required key and conditional keys.
Schema test_schema() {
  Schema s;
  s.section_doc("geometry", "Domain and initial fluid layout.");
  s.string("geometry.type", std::nullopt, {"dam_break", "still_water", "poiseuille"}, "Case geometry.");
  s.real("geometry.length", 1.0, "m", "Domain length.", Range{}.above(0));
  s.real("geometry.column_height", std::nullopt, "m", "Initial water column height.", Range{}.above(0))
      .when("geometry.type", {"dam_break", "still_water"});
  s.real("geometry.pressure_gradient", 0.0, "Pa/m", "Driving pressure gradient.").when("geometry.type", {"poiseuille"});
  s.real("numerics.cfl", 0.2, "-", "CFL number.", Range{}.above(0).at_most(1));
  s.integer("numerics.steps", 100, "-", "Number of time steps.", Range{}.at_least(1));
  s.boolean("output.vtk", true, "Write VTK files.");
  s.points("output.probes", "m", "Pressure probe positions.");
  s.real_array("output.times", std::vector<double>{}, "s", "Output times.", Range{}.at_least(0));
  s.string("output.prefix", "run", {}, "Output file prefix.");
  return s;
}

const std::string kValidCase =
    "[geometry]\n"
    "type = \"dam_break\"\n"
    "column_height = 0.5\n";

// The diagnostics of a case that must be rejected.
std::vector<Diagnostic> errors_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    CaseFile::parse(text, "case.toml", test_schema(), overrides);
  } catch (const CaseError& e) {
    return e.diagnostics;
  }
  ADD_FAILURE() << "case was accepted:\n" << text;
  return {};
}

Diagnostic single_error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const auto diags = errors_of(text, overrides);
  EXPECT_EQ(diags.size(), 1u) << CaseError(diags).what();
  return diags.empty() ? Diagnostic{} : diags.front();
}

CaseFile accepted(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return CaseFile::parse(text, "case.toml", test_schema(), overrides);
}

TEST(CaseFile, UnknownKeyNamesFileLineAndSuggestion) {
  const auto d = single_error_of(kValidCase + "\n[numerics]\n  cfll = 0.1\n");
  EXPECT_EQ(d.source, "case.toml");
  EXPECT_EQ(d.line, 6);
  EXPECT_EQ(d.column, 3);
  EXPECT_EQ(d.key, "numerics.cfll");
  EXPECT_EQ(d.format(), "case.toml:6:3: error: numerics.cfll: unknown key; did you mean 'numerics.cfl'?");
}

TEST(CaseFile, UnknownKeyWithoutCloseMatchListsSectionKeys) {
  const auto d = single_error_of(kValidCase + "[numerics]\nsmoothing_length = 0.1\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.message, "unknown key; allowed keys in [numerics]: 'cfl', 'steps'");
}

TEST(CaseFile, UnknownSectionListsSections) {
  const auto d = single_error_of(kValidCase + "[numerix]\ncfl = 0.1\n");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.key, "numerix");
  EXPECT_EQ(d.message, "unknown section; did you mean [numerics]? sections: 'geometry', 'numerics', 'output'");
}

// The section of a scheme this build leaves out is passed over unread: the same case file serves a build
// with and without it, and a key there, whatever its value, neither errs nor reaches the case.
TEST(CaseFile, AnAbsentSectionIsPassedOverUnread) {
  Schema s = test_schema();
  s.absent_section("isph");
  const CaseFile c =
      CaseFile::parse(kValidCase + "[isph]\nmesh_headroom = 0.25\nanything = \"at all\"\n", "case.toml", s, {});
  EXPECT_EQ(c.real("geometry.column_height"), 0.5);
  EXPECT_EQ(c.resolved_toml().find("isph"), std::string::npos);
  EXPECT_THROW(s.absent_section("geometry"), std::logic_error) << "a section the build has is not absent";
}

TEST(CaseFile, KeyOutsideSectionIsAnError) {
  const auto d = single_error_of("cfl = 0.1\n" + kValidCase);
  EXPECT_EQ(d.line, 1);
  EXPECT_EQ(d.message, "unknown key; parameters belong in a [section]; did you mean 'numerics.cfl'?");
}

TEST(CaseFile, OutOfRangeReportsAllowedRange) {
  const auto d = single_error_of(kValidCase + "[numerics]\ncfl = 2.5\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.column, 7);  // the value's position
  EXPECT_EQ(d.key, "numerics.cfl");
  EXPECT_EQ(d.message, "value 2.5 is out of range; allowed: 0 < value <= 1");
}

TEST(CaseFile, ExclusiveBoundIsEnforced) {
  const auto d = single_error_of(kValidCase + "[numerics]\ncfl = 0\n");
  EXPECT_EQ(d.message, "value 0 is out of range; allowed: 0 < value <= 1");
}

TEST(CaseFile, IntegerRangeIsEnforced) {
  const auto d = single_error_of(kValidCase + "[numerics]\nsteps = 0\n");
  EXPECT_EQ(d.message, "value 0 is out of range; allowed: value >= 1");
}

TEST(CaseFile, WrongTypeIsAnError) {
  const auto d = single_error_of(kValidCase + "[numerics]\ncfl = \"fast\"\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.message, "expected a real number, got a string");
}

TEST(CaseFile, RealNotAcceptedForInteger) {
  const auto d = single_error_of(kValidCase + "[numerics]\nsteps = 10.0\n");
  EXPECT_EQ(d.message, "expected an integer, got a real number");
}

TEST(CaseFile, IntegerAcceptedForReal) {
  const auto c = accepted(kValidCase + "[numerics]\ncfl = 1\n");
  EXPECT_DOUBLE_EQ(c.real("numerics.cfl"), 1.0);
}

TEST(CaseFile, NanIsRejected) {
  const auto d = single_error_of(kValidCase + "length = nan\n");
  EXPECT_EQ(d.message, "value nan is not allowed: a finite number is needed");
}

TEST(CaseFile, StringNotAllowedListsAllowedValues) {
  const auto d = single_error_of("[geometry]\ntype = \"foo\"\n");
  EXPECT_EQ(d.line, 2);
  EXPECT_EQ(d.message, "'foo' is not allowed; allowed: 'dam_break', 'still_water', 'poiseuille'");
}

TEST(CaseFile, PointsMustBePairsOfNumbers) {
  const auto diags = errors_of(kValidCase + "[output]\nprobes = [[0.1, 0.0],\n  [1.0],\n  [\"a\", 2]]\n");
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags[0].line, 6);
  EXPECT_EQ(diags[0].column, 3);
  EXPECT_EQ(diags[0].message, "point 2 must be a pair of numbers [x, z], got an array");
  EXPECT_EQ(diags[1].line, 7);
  EXPECT_EQ(diags[1].message, "point 3 must be a pair of numbers [x, z], got an array");
}

TEST(CaseFile, PointsAreRead) {
  const auto c = accepted(kValidCase + "[output]\nprobes = [[0.1, 0], [2, 0.5]]\n");
  const std::vector<Point> expected{{0.1, 0.0}, {2.0, 0.5}};
  EXPECT_EQ(c.points("output.probes"), expected);
}

TEST(CaseFile, RealArrayElementOutOfRange) {
  const auto d = single_error_of(kValidCase + "[output]\ntimes = [0.0, 1, -2.0]\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_EQ(d.column, 18);
  EXPECT_EQ(d.message, "element 3: value -2 is out of range; allowed: value >= 0");
}

TEST(CaseFile, DefaultsFilled) {
  const auto c = accepted(kValidCase);
  EXPECT_DOUBLE_EQ(c.real("numerics.cfl"), 0.2);
  EXPECT_EQ(c.integer("numerics.steps"), 100);
  EXPECT_TRUE(c.boolean("output.vtk"));
  EXPECT_TRUE(c.points("output.probes").empty());
  EXPECT_TRUE(c.real_array("output.times").empty());
  EXPECT_EQ(c.string("output.prefix"), "run");
  EXPECT_FALSE(c.given("numerics.cfl"));
  EXPECT_TRUE(c.given("geometry.column_height"));
}

TEST(CaseFile, OverrideReplacesValue) {
  const auto c = accepted(kValidCase + "[numerics]\ncfl = 0.1\n",
                          {"numerics.cfl=0.3", "geometry.type=still_water", "output.probes=[[0.1,0.0]]"});
  EXPECT_DOUBLE_EQ(c.real("numerics.cfl"), 0.3);
  EXPECT_EQ(c.string("geometry.type"), "still_water");  // a bare word is a string
  EXPECT_EQ(c.points("output.probes"), (std::vector<Point>{{0.1, 0.0}}));
  EXPECT_TRUE(c.given("output.probes"));
}

TEST(CaseFile, BadOverrideIsAnError) {
  const auto d = single_error_of(kValidCase, {"numerics.cfl=2"});
  EXPECT_EQ(d.source, "--set numerics.cfl=2");
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.format(), "--set numerics.cfl=2: error: numerics.cfl: value 2 is out of range; allowed: 0 < value <= 1");
}

TEST(CaseFile, OverrideOfUnknownKeyIsAnError) {
  const auto d = single_error_of(kValidCase, {"numeric.cfl=0.1"});
  EXPECT_EQ(d.source, "--set numeric.cfl=0.1");
  EXPECT_EQ(d.message, "unknown key; did you mean 'numerics.cfl'?");
}

TEST(CaseFile, OverrideKeyWithoutSectionIsAnError) {
  const auto d = single_error_of(kValidCase, {"zzzz=1"});
  EXPECT_EQ(d.message, "unknown key; keys have the form 'section.name'; sections: 'geometry', 'numerics', 'output'");
}

TEST(CaseFile, OverrideWithoutEqualsIsAnError) {
  const auto d = single_error_of(kValidCase, {"numerics.cfl"});
  EXPECT_EQ(d.format(), "--set numerics.cfl: error: expected KEY=VALUE");
}

TEST(CaseFile, ConditionalKeyRejectedWhenNotApplicable) {
  const auto d = single_error_of("[geometry]\ntype = \"poiseuille\"\ncolumn_height = 0.5\n");
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.column, 1);
  EXPECT_EQ(d.key, "geometry.column_height");
  EXPECT_EQ(d.message,
            "not used when geometry.type = 'poiseuille' "
            "(it applies when geometry.type is one of 'dam_break', 'still_water')");
}

TEST(CaseFile, ConditionFollowsOverride) {
  const auto d = single_error_of(kValidCase, {"geometry.type=poiseuille"});
  EXPECT_EQ(d.line, 3);  // the file's column_height no longer applies
  EXPECT_EQ(d.key, "geometry.column_height");
}

TEST(CaseFile, RequiredKeyMissing) {
  const auto d = single_error_of("[numerics]\ncfl = 0.1\n");
  EXPECT_EQ(d.format(), "case.toml: error: geometry.type: required key missing");
}

TEST(CaseFile, ConditionalRequiredKeyMissing) {
  const auto d = single_error_of("[geometry]\ntype = \"still_water\"\n");
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.key, "geometry.column_height");
  EXPECT_EQ(d.message, "required key missing (needed when geometry.type is one of 'dam_break', 'still_water')");
}

TEST(CaseFile, InapplicableKeyNotRequired) {
  const auto c = accepted("[geometry]\ntype = \"poiseuille\"\n");
  EXPECT_FALSE(c.applies("geometry.column_height"));
  EXPECT_TRUE(c.applies("geometry.pressure_gradient"));
}

TEST(CaseFile, AllErrorsReportedTogether) {
  const std::string text =
      "[numerics]\n"
      "steps = 1.5\n"
      "cfl = 3\n"
      "[output]\n"
      "vtk = 1\n"
      "prefx = \"a\"\n";
  const auto diags = errors_of(text, {"output.times=[-1.0]"});
  ASSERT_EQ(diags.size(), 6u) << CaseError(diags).what();
  // positioned errors in file order, then the others
  EXPECT_EQ(diags[0].line, 2);
  EXPECT_EQ(diags[1].line, 3);
  EXPECT_EQ(diags[2].line, 5);
  EXPECT_EQ(diags[3].line, 6);
  EXPECT_EQ(diags[4].source, "--set output.times=[-1.0]");
  EXPECT_EQ(diags[5].message, "required key missing");
}

TEST(CaseFile, ErrorTextListsEveryDiagnostic) {
  try {
    CaseFile::parse("[numerics]\ncfl = 3\n", "case.toml", test_schema());
    FAIL() << "case was accepted";
  } catch (const CaseError& e) {
    EXPECT_STREQ(e.what(),
                 "case.toml:2:7: error: numerics.cfl: value 3 is out of range; allowed: 0 < value <= 1\n"
                 "case.toml: error: geometry.type: required key missing");
  }
}

TEST(CaseFile, SyntaxErrorHasLine) {
  const auto d = single_error_of("[geometry]\ntype = \"dam_break\"\ncolumn_height = = 0.5\n");
  EXPECT_EQ(d.source, "case.toml");
  EXPECT_EQ(d.line, 3);
  EXPECT_GT(d.column, 0);
  EXPECT_TRUE(d.key.empty());
  EXPECT_FALSE(d.message.empty());
}

TEST(CaseFile, NestedTableIsAnError) {
  const auto d = single_error_of(kValidCase + "[numerics.sub]\ncfl = 0.1\n");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.key, "numerics.sub");
  EXPECT_EQ(d.message, "sections are one level deep");
}

TEST(CaseFile, ArrayOfTablesIsAnError) {
  const auto d = single_error_of(kValidCase + "[[numerics]]\ncfl = 0.1\n");
  EXPECT_EQ(d.line, 4);
  EXPECT_EQ(d.message, "arrays of tables are not supported; sections are one level deep");
}

TEST(CaseFile, AskingForUnknownOrInapplicableKeyIsLogicError) {
  const auto c = accepted(kValidCase);
  EXPECT_THROW(c.real("numerics.nope"), std::logic_error);
  EXPECT_THROW(c.real("geometry.pressure_gradient"), std::logic_error);  // does not apply to dam_break
  EXPECT_THROW(c.integer("numerics.cfl"), std::logic_error);             // wrong type
}

TEST(CaseFile, TextKeepsOverrides) {
  const auto c = accepted(kValidCase, {"numerics.cfl=0.1", "output.prefix=dam"});
  EXPECT_EQ(c.text(), kValidCase +
                          "\n# Command-line overrides, applied after the case file:\n"
                          "# --set numerics.cfl=0.1\n"
                          "# --set output.prefix=dam\n");
}

TEST(CaseFile, ResolvedTomlReloadsToSameValues) {
  const auto c = accepted(kValidCase + "[output]\nprobes = [[0.1, 0]]\n", {"numerics.cfl=0.5"});
  const std::string resolved = c.resolved_toml();
  EXPECT_NE(resolved.find("[numerics]\ncfl = 0.5\nsteps = 100  # default\n"), std::string::npos) << resolved;
  EXPECT_EQ(resolved.find("pressure_gradient"), std::string::npos);  // does not apply
  const auto again = CaseFile::parse(resolved, "resolved.toml", test_schema());
  EXPECT_DOUBLE_EQ(again.real("numerics.cfl"), 0.5);
  EXPECT_DOUBLE_EQ(again.real("geometry.length"), 1.0);
  EXPECT_EQ(again.points("output.probes"), c.points("output.probes"));
  EXPECT_EQ(again.string("output.prefix"), "run");
}

TEST(CaseFile, LoadReadsFileAndNamesIt) {
  const auto path =
      std::filesystem::temp_directory_path() / ("gravelsph_test_case_file_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(path) << "[geometry]\ntype = \"dam_break\"\n";
  try {
    CaseFile::load(path, test_schema());
    ADD_FAILURE() << "case was accepted";
  } catch (const CaseError& e) {
    ASSERT_EQ(e.diagnostics.size(), 1u);
    EXPECT_EQ(e.diagnostics[0].source, path.string());
    EXPECT_EQ(e.diagnostics[0].key, "geometry.column_height");
  }
  std::filesystem::remove(path);
}

TEST(CaseFile, MissingFileIsAnError) {
  EXPECT_THROW(CaseFile::load("/nonexistent/gravelsph/case.toml", test_schema()), CaseError);
}

TEST(Schema, MarkdownListsEveryKey) {
  const Schema s = test_schema();
  const std::string md = s.markdown();
  for (const auto& p : s.params()) {
    EXPECT_NE(md.find("| `" + p.key + "` |"), std::string::npos) << p.key;
  }
  EXPECT_NE(md.find("## [geometry]\n\nDomain and initial fluid layout.\n\n| key | type | default | unit |"),
            std::string::npos);
  EXPECT_NE(md.find("| `numerics.cfl` | real | `0.2` | - | `0 < value <= 1` |  | CFL number. |"), std::string::npos)
      << md;
}

TEST(Schema, MarkdownShowsConditionsAndRequired) {
  const std::string md = test_schema().markdown();
  EXPECT_NE(md.find("| `geometry.column_height` | real | *required* | m | `value > 0` | "
                    "`geometry.type` = `dam_break` or `still_water` | Initial water column height. |"),
            std::string::npos)
      << md;
}

TEST(Schema, DuplicateKeyIsLogicError) {
  Schema s;
  s.real("a.b", 1.0, "-", "x");
  EXPECT_THROW(s.real("a.b", 1.0, "-", "x"), std::logic_error);
  EXPECT_THROW(s.real("nodot", 1.0, "-", "x"), std::logic_error);
  EXPECT_THROW(s.real("a.b.c", 1.0, "-", "x"), std::logic_error);
}

TEST(Schema, VerifyRejectsConditionOnUnknownKey) {
  Schema s;
  s.real("a.b", 1.0, "-", "x").when("a.kind", {"k"});
  EXPECT_THROW(s.verify(), std::logic_error);
}

TEST(Schema, VerifyRejectsDefaultOutOfRange) {
  Schema s;
  s.real("a.b", 2.0, "-", "x", Range{}.at_most(1));
  EXPECT_THROW(s.verify(), std::logic_error);
}

// `include = "FILE"`: the included values come first, the including file's replace them, errors in the
// included file name that file, and an include that comes back to itself is refused.
// A folder of the test's own: ctest runs the tests of this file in parallel processes.
struct IncludeFiles {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("gravelsph_include_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
       std::to_string(::getpid()));
  IncludeFiles() { std::filesystem::create_directories(dir / "beds"); }
  ~IncludeFiles() { std::filesystem::remove_all(dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

TEST(CaseFile, IncludedValuesAreReplacedByTheIncludingFile) {
  IncludeFiles f;
  f.write("beds/base.toml", "[geometry]\ntype = \"dam_break\"\ncolumn_height = 0.5\n[numerics]\ncfl = 0.3\n");
  const auto path = f.write("case.toml", "include = \"beds/base.toml\"\n[numerics]\ncfl = 0.1\n");
  const CaseFile c = CaseFile::load(path, test_schema());
  EXPECT_EQ(c.real("geometry.column_height"), 0.5);
  EXPECT_EQ(c.real("numerics.cfl"), 0.1);
  EXPECT_NE(c.text().find("# ---- included from"), std::string::npos) << "the stored text shows the include";
}

TEST(CaseFile, ErrorInAnIncludedFileNamesThatFileAndLine) {
  IncludeFiles f;
  f.write("beds/base.toml", "[geometry]\ntype = \"dam_break\"\ncolumn_height = -1\n");
  const auto path = f.write("case.toml", "include = \"beds/base.toml\"\n");
  try {
    CaseFile::load(path, test_schema());
    FAIL() << "a negative height was accepted";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("base.toml:3:"), std::string::npos) << msg;
  }
}

TEST(CaseFile, IncludeCycleAndMissingIncludeAreErrors) {
  IncludeFiles f;
  f.write("a.toml", "include = \"b.toml\"\n[geometry]\ntype = \"dam_break\"\ncolumn_height = 0.5\n");
  f.write("b.toml", "include = \"a.toml\"\n");
  try {
    CaseFile::load(f.dir / "a.toml", test_schema());
    FAIL() << "a cycle was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("includes itself"), std::string::npos) << e.what();
  }
  const auto path =
      f.write("c.toml", "include = \"missing.toml\"\n[geometry]\ntype = \"dam_break\"\ncolumn_height = 1\n");
  try {
    CaseFile::load(path, test_schema());
    FAIL() << "a missing include was accepted";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("c.toml:1:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot read"), std::string::npos) << msg;
  }
}

TEST(CaseFile, AMissingIncludeNamesThePathItWasLookedForAs) {
  IncludeFiles f;
  const auto path = f.write("c.toml", "include = \"beds/missing.toml\"\n");
  try {
    CaseFile::load(path, test_schema());
    FAIL() << "a missing include was accepted";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("looked for as " + (f.dir / "beds" / "missing.toml").string() + ": no such file"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("an include is relative to the file that includes it"), std::string::npos) << msg;
  }
}

// A device (/dev/zero would give 2 GB of zeros before a parse error) and an oversized file are refused
// without being read.
TEST(CaseFile, OnlyRegularFilesUnderTheSizeLimitAreRead) {
  IncludeFiles f;
  auto error_of = [&](const std::string& include) {
    try {
      CaseFile::load(f.write("c.toml", "include = \"" + include + "\"\n"), test_schema());
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("/dev/zero").find("it is a device, not a regular file"), std::string::npos);
  EXPECT_NE(error_of(f.dir.string()).find("it is a folder"), std::string::npos);
  f.write("big.toml", std::string(max_case_file_bytes + 1, '#'));
  EXPECT_NE(error_of("big.toml").find("more than the 1048576 a case file may have"), std::string::npos)
      << error_of("big.toml");
  try {
    CaseFile::load("/dev/zero", test_schema());
    FAIL() << "/dev/zero was read as a case file";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: error: cannot read the case file: it is a device"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gs::config
