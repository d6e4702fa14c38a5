#include <gtest/gtest.h>

#include "flexfly/core/error.hpp"
#include "flexfly/io/case.hpp"

using namespace flexfly;
using namespace flexfly::io;

namespace {
Schema test_schema() {
  Schema s;
  s.section("wing", "Wing geometry.");
  s.real("wing.R", 0.0505, "m", "Wing length.").positive();
  s.real("wing.c_m", 0.0183, "m", "Mean chord.").positive();
  s.string("wing.planform", "hawkmoth2", "Planform.").one_of({"hawkmoth2", "hawkmoth1", "ellipse"});
  s.integer("steps", 100, "-", "Steps.").at_least(1);
  s.boolean("rigid", true, "Rigid wing.");
  s.reals("aoa", {40.0}, "deg", "Angles of attack.").range(-90, 90);
  return s;
}

// The message of the InputError that loading `text` raises.
std::string error_of(const std::string& text, const std::vector<std::string>& set = {}) {
  const Schema s = test_schema();
  try {
    load_case(s, "case.toml", text, set);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}
bool has(const std::string& m, const std::string& part) { return m.find(part) != std::string::npos; }
}  // namespace

TEST(Case, DefaultsAndValues) {
  const Schema s = test_schema();
  const Case c = load_case(s, "case.toml", "steps = 5\n[wing]\nR = 0.05\n");
  EXPECT_EQ(c.integer("steps"), 5);
  EXPECT_DOUBLE_EQ(c.real("wing.R"), 0.05);
  EXPECT_DOUBLE_EQ(c.real("wing.c_m"), 0.0183);
  EXPECT_TRUE(c.given("wing.R"));
  EXPECT_FALSE(c.given("wing.c_m"));
  EXPECT_EQ(c.where("wing.R"), "case.toml:3");
  EXPECT_EQ(c.given_keys("wing"), std::vector<std::string>{"wing.R"});
  EXPECT_TRUE(c.given_keys("air").empty());
}

TEST(Case, IntegerIsAcceptedAsRealAndScalarAsList) {
  const Schema s = test_schema();
  const Case c = load_case(s, "case.toml", "aoa = 20\n[wing]\nR = 1\n");
  EXPECT_DOUBLE_EQ(c.real("wing.R"), 1.0);
  ASSERT_EQ(c.reals("aoa").size(), 1u);
  EXPECT_DOUBLE_EQ(c.reals("aoa")[0], 20.0);
}

TEST(Case, EmptyListOnlyWhereTheKeyAllowsIt) {
  Schema s = test_schema();
  s.reals("angles", {90.0}, "deg", "Output angles; empty writes none.").range(0, 360).allow_empty();
  const Case c = load_case(s, "case.toml", "angles = []\n", {});
  EXPECT_TRUE(c.reals("angles").empty());
  EXPECT_TRUE(load_case(s, "case.toml", "steps = 1\n", {"angles=[]"}).reals("angles").empty());
  EXPECT_THROW(load_case(s, "case.toml", "aoa = []\n", {}), InputError);
}

TEST(Case, OverridesApplyWithTomlLiteralsAndBareWords) {
  const Schema s = test_schema();
  const Case c = load_case(s, "case.toml", "steps = 5\n",
                           {"aoa=[10, 20, 40, 60]", "wing.planform=ellipse", "steps=7"});
  EXPECT_EQ(c.reals("aoa").size(), 4u);
  EXPECT_EQ(c.string("wing.planform"), "ellipse");
  EXPECT_EQ(c.integer("steps"), 7);
  EXPECT_EQ(c.where("steps"), "--set");
}

TEST(CaseBadInput, WrongType) {
  const auto m = error_of("[wing]\nR = \"long\"\n");
  EXPECT_TRUE(has(m, "case.toml:2")) << m;
  EXPECT_TRUE(has(m, "wing.R")) << m;
  EXPECT_TRUE(has(m, "expected a number")) << m;
  EXPECT_TRUE(has(m, "found the string \"long\"")) << m;
}

TEST(CaseBadInput, OutOfRange) {
  const auto m = error_of("[wing]\nR = -0.05\n");
  EXPECT_TRUE(has(m, "expected a value in (0, inf) m")) << m;
  EXPECT_TRUE(has(m, "found -0.05")) << m;
}

TEST(CaseBadInput, UnknownKeyGetsDidYouMean) {
  const auto m = error_of("[wing]\nRr = 0.05\n");
  EXPECT_TRUE(has(m, "did you mean 'wing.R'")) << m;
  EXPECT_TRUE(has(m, "case.toml:2")) << m;
}

TEST(CaseBadInput, KeyInTheWrongTable) {
  const auto m = error_of("R = 0.05\n");
  EXPECT_TRUE(has(m, "did you mean 'wing.R'")) << m;
}

TEST(CaseBadInput, UnknownTable) {
  const auto m = error_of("[wings]\nR = 0.05\n");
  EXPECT_TRUE(has(m, "did you mean [wing]")) << m;
}

TEST(CaseBadInput, MalformedToml) {
  const auto m = error_of("[wing\nR = 0.05\n");
  EXPECT_TRUE(has(m, "malformed TOML")) << m;
  EXPECT_TRUE(has(m, "case.toml:1")) << m;
}

TEST(CaseBadInput, MissingFile) {
  const Schema s = test_schema();
  try {
    load_case(s, "/nonexistent/case.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "/nonexistent/case.toml: case file not found")) << e.what();
  }
}

TEST(CaseBadInput, ChoiceMisspelt) {
  const auto m = error_of("[wing]\nplanform = \"hawkmoth3\"\n");
  EXPECT_TRUE(has(m, "one of:")) << m;
  EXPECT_TRUE(has(m, "did you mean \"hawkmoth2\"")) << m;
}

TEST(CaseBadInput, IntegerExpected) {
  const auto m = error_of("steps = 2.5\n");
  EXPECT_TRUE(has(m, "expected an integer")) << m;
  EXPECT_TRUE(has(error_of("steps = 0\n"), "[1, 2147483647]"));
  // Beyond int: refused, never truncated (4294967297 would wrap to 1).
  const auto big = error_of("steps = 4294967297\n");
  EXPECT_TRUE(has(big, "found 4294967297")) << big;
}

TEST(CaseBadInput, ArrayOfWrongElements) {
  const auto m = error_of("aoa = [10, \"x\"]\n");
  EXPECT_TRUE(has(m, "an array holding the string")) << m;
  EXPECT_TRUE(has(error_of("aoa = [10, 120]\n"), "found 120 in the array"));
}

TEST(CaseBadInput, BooleanExpected) {
  EXPECT_TRUE(has(error_of("rigid = 1\n"), "expected a boolean"));
}

TEST(CaseBadInput, BadOverrides) {
  EXPECT_TRUE(has(error_of("\n", {"steps"}), "expected key=value"));
  EXPECT_TRUE(has(error_of("\n", {"wing.RR=1"}), "did you mean 'wing.R'"));
  EXPECT_TRUE(has(error_of("\n", {"wing.R=-1"}), "--set: key 'wing.R'"));
}

TEST(CaseBadInput, NonFiniteNumber) {
  EXPECT_TRUE(has(error_of("[wing]\nR = inf\n"), "expected a finite number"));
  EXPECT_TRUE(has(error_of("[wing]\nc_m = nan\n"), "expected a finite number"));
}

TEST(Case, ResolvedCaseReloadsToTheSameValues) {
  const Schema s = test_schema();
  const Case a = load_case(s, "case.toml", "aoa = [10, 20]\n[wing]\nR = 0.04\n");
  const std::string text = a.resolved_toml();
  const Case b = load_case(s, "resolved.toml", text);
  EXPECT_DOUBLE_EQ(b.real("wing.R"), 0.04);
  EXPECT_EQ(b.reals("aoa").size(), 2u);
  EXPECT_EQ(b.string("wing.planform"), "hawkmoth2");
}

TEST(Case, ReferenceIsAValidCaseWithEveryKey) {
  const Schema s = test_schema();
  const std::string ref = reference_toml(s);
  for (const auto& k : s.keys()) {
    const std::string leaf = k.key.substr(k.key.rfind('.') + 1);
    EXPECT_TRUE(has(ref, "\n" + leaf + " = ")) << k.key;
  }
  const Case c = load_case(s, "reference.toml", ref);
  EXPECT_DOUBLE_EQ(c.real("wing.R"), 0.0505);
}

TEST(Case, FailNamesTheKeyAndItsOrigin) {
  const Schema s = test_schema();
  const Case c = load_case(s, "case.toml", "[wing]\nR = 0.01\n");
  try {
    c.fail("wing.R", "R larger than c_m", "R = 0.01 m < c_m = 0.0183 m");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "case.toml:2: key 'wing.R': expected R larger than c_m")) << e.what();
  }
}
