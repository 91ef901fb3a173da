// Enum fields of the config visitor (sim/core/config.hpp): read from their name, printed by
// name exactly as the same text in a string field would be, a bad value refused with the list
// of names.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/core/config.hpp"

namespace {

enum class Family { above, below, both };
constexpr auto enum_names(Family) { return cfg::names("above", "below", "both"); }

struct WithEnum {
  Family family = Family::both;
  std::vector<Family> order{Family::above, Family::below};
  template <class A> void visit(A& a) {
    a.field("family", family, "which family");
    a.field("order", order, "search order");
  }
};

// The same keys as strings: what the resolved YAML held before a mode became an enum.
struct WithString {
  std::string family = "both";
  std::vector<std::string> order{"above", "below"};
  template <class A> void visit(A& a) {
    a.field("family", family, "which family");
    a.field("order", order, "search order");
  }
};

std::string error_of(const std::string& yaml) {
  WithEnum c;
  try {
    cfg::load(YAML::Load(yaml), "s.yaml", c);
  } catch (const cfg::Error& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigEnum, ReadsEachValueByItsName) {
  WithEnum c;
  cfg::load(YAML::Load("family: below\norder: [both, above, below]\n"), "s.yaml", c);
  EXPECT_EQ(c.family, Family::below);
  EXPECT_EQ(c.order, (std::vector<Family>{Family::both, Family::above, Family::below}));
  WithEnum d;
  cfg::load(YAML::Load("family: above\n"), "s.yaml", d);
  EXPECT_EQ(d.family, Family::above);
}

TEST(ConfigEnum, AbsentKeepsTheDefault) {
  WithEnum c;
  cfg::load(YAML::Load("{}"), "s.yaml", c);
  EXPECT_EQ(c.family, Family::both);
}

TEST(ConfigEnum, PrintsByNameAsAStringFieldWould) {
  WithEnum e;
  WithString s;
  EXPECT_EQ(cfg::dump(e), cfg::dump(s));
  e.family = Family::above;
  e.order = {Family::below};
  s.family = "above";
  s.order = {"below"};
  EXPECT_EQ(cfg::dump(e), cfg::dump(s));
  EXPECT_NE(cfg::dump(e).find("family: above"), std::string::npos);
  // And what is printed reads back to the same values.
  WithEnum again;
  cfg::load(YAML::Load(cfg::dump(e)), "dump.yaml", again);
  EXPECT_EQ(again.family, Family::above);
  EXPECT_EQ(again.order, std::vector<Family>{Family::below});
}

TEST(ConfigEnum, ABadValueNamesFileKeyAndTheChoices) {
  EXPECT_EQ(error_of("family: sideways\n"), "s.yaml: family: must be one of above, below, both");
  EXPECT_EQ(error_of("family: Above\n"), "s.yaml: family: must be one of above, below, both");
  EXPECT_EQ(error_of("family: [above]\n"), "s.yaml: family: must be one of above, below, both");
  EXPECT_EQ(error_of("family: 1\n"), "s.yaml: family: must be one of above, below, both");
  EXPECT_EQ(error_of("order: [above, up]\n"), "s.yaml: order[1]: must be one of above, below, both");
}

TEST(ConfigEnum, SetOverridesByName) {
  YAML::Node root = YAML::Load("family: above\n");
  cfg::apply_set(root, "s.yaml", "family=below");
  WithEnum c;
  cfg::load(root, "s.yaml", c);
  EXPECT_EQ(c.family, Family::below);
}

TEST(ConfigEnum, NameOfAndParse) {
  static_assert(cfg::name_of(Family::both) == "both");
  Family f = Family::above;
  EXPECT_TRUE(cfg::parse_enum("both", f));
  EXPECT_EQ(f, Family::both);
  EXPECT_FALSE(cfg::parse_enum("neither", f));
  EXPECT_EQ(f, Family::both);
  EXPECT_EQ(cfg::one_of<Family>(), "must be one of above, below, both");
}

}  // namespace
