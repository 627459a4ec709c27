// docs/parameters.md is the one place the case parameters are documented: it must be what the
// schema generates (regenerate with `build/gravelsph params > docs/parameters.md`).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "built_schemes.hpp"
#include "case/case_schema.hpp"
#include "case/setup.hpp"
#include "config/case_file.hpp"

TEST(ParameterDocs, MatchTheSchema) {
  GRAVELSPH_SKIP_WITHOUT_ISPH();  // the document describes the build of both schemes
  std::ifstream in(std::string(GRAVELSPH_SOURCE_DIR) + "/docs/parameters.md");
  ASSERT_TRUE(in) << "docs/parameters.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), gs::parameter_reference()) << "regenerate: build/gravelsph params > docs/parameters.md";
}

// Every shipped case file (cases/*.toml; cases/beds/ holds the parts they include) is valid and sets up;
// a build without the incompressible scheme refuses its cases by naming the scheme, and only those.
TEST(CaseFiles, ShippedCasesAreValid) {
  int cases = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GRAVELSPH_SOURCE_DIR) + "/cases")) {
    if (e.path().extension() != ".toml") continue;
    ++cases;
    try {
      gs::set_up(gs::config::CaseFile::load(e.path(), gs::case_schema()));
    } catch (const std::exception& err) {
      const bool scheme_left_out =
          !gs::test::built_with("isph") &&
          std::string(err.what()).find("numerics.scheme: 'isph' is not allowed") != std::string::npos;
      EXPECT_TRUE(scheme_left_out) << e.path() << ": " << err.what();
    }
  }
  EXPECT_GE(cases, 15) << "the eight cases of the paper and the verification cases";
}

// A bad value in a real case file names the file, the line and what is allowed.
TEST(CaseFiles, BadValueNamesFileLineAndAllowedRange) {
  const std::string text =
      "[case]\nname = \"x\"\n[geometry]\ntype = \"dam_break\"\n[numerics]\nparticle_spacing = -1\nend_time = 1\n"
      "[output]\nsnapshot_interval = 0.1\n";
  try {
    gs::config::CaseFile::parse(text, "bad.toml", gs::case_schema());
    FAIL() << "a negative particle spacing was accepted";
  } catch (const gs::config::CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.toml:6:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("numerics.particle_spacing"), std::string::npos) << msg;
    EXPECT_NE(msg.find("value > 0"), std::string::npos) << msg;
  }
}
