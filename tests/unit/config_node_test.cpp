#include "common/config_node.h"

#include <functional>

#include <gtest/gtest.h>

#include "support/config_error.h"

namespace evtol {
namespace {

TEST(ConfigNode, ErrorsNameFileKeyPathAndExpectation) {
  const ConfigNode root = ConfigNode::from_string(
      "rotors:\n  - radius_m: 1.5\n  - radius_m: -1\n", "config/aircraft/x.yaml");
  const auto rotors = MapReader(root).required("rotors").elements();
  MapReader r2(rotors[1]);
  EXPECT_EQ(test::config_error_of([&] { r2.positive("radius_m"); }),
            "config/aircraft/x.yaml: rotors[1].radius_m: must be > 0, got -1 (line 3)");
}

TEST(ConfigNode, MissingUnknownAndMistypedKeys) {
  const ConfigNode root =
      ConfigNode::from_string("rotor:\n  blades: five\n  radiuss_m: 2\n", "f.yaml");
  MapReader top(root);
  MapReader rotor(top.required("rotor"));
  EXPECT_EQ(test::config_error_of([&] { rotor.positive_int("blades"); }),
            "f.yaml: rotor.blades: expected an integer, got 'five' (line 2)");
  EXPECT_NE(test::config_error_of([&] { rotor.required("radius_m"); }).find("rotor: missing required key 'radius_m'"),
            std::string::npos);
  EXPECT_NE(test::config_error_of([&] { rotor.finish(); }).find("f.yaml: rotor.radiuss_m: unknown key 'radiuss_m'"),
            std::string::npos);
}

TEST(ConfigNode, ChoiceListsTheAllowedValues) {
  const ConfigNode root = ConfigNode::from_string("direction: up\n", "f.yaml");
  MapReader m(root);
  EXPECT_EQ(test::config_error_of([&] { m.choice("direction", {"ccw", "cw"}); }),
            "f.yaml: direction: must be one of {ccw, cw}, got 'up' (line 1)");
}

TEST(ConfigNode, SyntaxErrorsNameTheLine) {
  EXPECT_EQ(test::config_error_of([] { ConfigNode::from_string("a: [1, 2\nb: 3\n", "bad.yaml"); }).rfind("bad.yaml: line ", 0),
            0u);
  EXPECT_EQ(test::config_error_of([] { ConfigNode::load_file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open file");
}

TEST(ConfigNode, NonFiniteNumbersAreRejected) {
  const ConfigNode root = ConfigNode::from_string("x: .nan\n", "f.yaml");
  MapReader m(root);
  EXPECT_NE(test::config_error_of([&] { m.required_double("x"); }).find("expected a finite number"), std::string::npos);
}

// YAML 1.2 3.2.1.1: keys are unique; yaml-cpp would answer with the first of two.
TEST(ConfigNode, AKeyGivenTwiceIsAnErrorAnywhereInTheDocument) {
  EXPECT_EQ(test::config_error_of([] { ConfigNode::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml: a: the key is given twice (lines 1 and 3); each key may appear once");
  EXPECT_EQ(test::config_error_of(
                [] { ConfigNode::from_string("top:\n  list:\n    - {x: 1, y: 2}\n    - {x: 1, x: 2}\n", "d.yaml"); }),
            "d.yaml: top.list[1].x: the key is given twice (lines 4 and 4); each key may appear once");
  EXPECT_NO_THROW(ConfigNode::from_string("a: {x: 1}\nb: {x: 1}\n", "ok.yaml"));  // the same key in two maps
}

}  // namespace
}  // namespace evtol
