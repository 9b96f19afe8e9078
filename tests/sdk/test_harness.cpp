// The harness runs one node without YAML; Context checks ports and types.
#include <gtest/gtest.h>

#include "perspecta/messages.hpp"
#include "perspecta/roles/spatial_judge.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {

// A judge by sign of the azimuth (an example of the role base class).
class SignJudge : public SpatialJudge {
 public:
  Side judge(const Eigen::Vector3d& o) const override {
    const double az = std::atan2(o.y(), o.x());
    return az > theta_ ? Side::left : az < -theta_ ? Side::right : Side::central;
  }

 protected:
  void configure(Spec& s) override {
    s.describe("sign judge");
    s.param(theta_deg_, "theta_deg", "central half-width", 7.5).range(0, 90);
  }
  void open(Context&) override { theta_ = deg2rad(theta_deg_); }

 private:
  double theta_deg_ = 7.5, theta_ = 0;
};

class Needy : public Node {
 public:
  void setup(Spec& s) override {
    s.input<HeadPoses>("heads");
    s.output<Objects>("objects");
    s.param(path_, "path", "a file", "").required().input_file();
  }
  void process(Context& c) override { c.emit("objects", Objects{}); }

 private:
  std::string path_;
};

TEST(Harness, RunsARoleNodeAndReturnsItsOutput) {
  perspecta::testing::Harness h(std::make_unique<SignJudge>());
  h.param("theta_deg", 10.0).open();
  auto heads = std::make_shared<HeadPoses>();
  HeadPose hp;
  hp.T_K_H = pose_from_ypr({2, 0, 0}, kPi, 0, 0);   // at x = 2 m looking back at the camera
  heads->heads.push_back(hp);
  auto objects = std::make_shared<Objects>();
  Object left, right;
  left.label = "left_of_person";
  left.position_R = {1, -0.5, 0};   // the person's left is the robot's right
  right.label = "right_of_person";
  right.position_R = {1, 0.5, 0};
  objects->objects = {left, right};
  h.push("heads", heads).push("objects", objects);
  ASSERT_TRUE(h.tick());
  auto sides = h.output<SideMatrix>("sides");
  ASSERT_TRUE(sides);
  ASSERT_EQ(sides->heads, 1);
  ASSERT_EQ(sides->objects, 2);
  EXPECT_EQ(sides->at(0, 0), Side::left);
  EXPECT_EQ(sides->at(0, 1), Side::right);
}

TEST(Harness, ReportsEveryParameterProblemAtOpen) {
  perspecta::testing::Harness h(std::make_unique<Needy>(), "needy");
  h.param("nope", 1);
  try {
    h.open();
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("nope: unknown parameter"), std::string::npos) << m;
    EXPECT_NE(m.find("path: required parameter is missing"), std::string::npos) << m;
  }
}

TEST(Harness, MissingFileParameterIsNamed) {
  perspecta::testing::Harness h(std::make_unique<Needy>(), "needy");
  h.param("path", "/no/such/file.bin");
  try {
    h.open();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("path: file not found: /no/such/file.bin"), std::string::npos) << e.what();
  }
}

TEST(Context, WrongTypeAndUnknownPortAreNamed) {
  perspecta::testing::Harness h(std::make_unique<SignJudge>(), "judge");
  h.open();
  EXPECT_THROW(h.push("heads", std::make_shared<Objects>()), RuntimeFailure);
  EXPECT_THROW(h.push("faces", std::make_shared<HeadPoses>()), RuntimeFailure);
  // A required input that is absent is named.
  h.push("heads", std::make_shared<HeadPoses>());
  try {
    h.tick();
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("judge: input 'objects' has no message this tick"), std::string::npos)
        << e.what();
  }
}

}  // namespace

namespace {
// Counts the messages on every input, declared or named by the parameter `extra`.
class Tally : public Node {
 public:
  void setup(Spec& s) override {
    s.optional_input<AnyMessage>("base");
    s.param(extra_, "extra", "more inputs", std::vector<std::string>{"one"}).input_ports();
  }
  void process(Context& c) override {
    for (const auto& slot : c.inputs())
      if (slot.message) seen.push_back(slot.name);
  }
  std::vector<std::string> seen;

 private:
  std::vector<std::string> extra_;
};
}  // namespace

TEST(NodeInstance, InputPortsNamedByAParameterFollowTheDeclaredOnes) {
  NodeInstance inst(std::unique_ptr<Node, NodeInstance::Deleter>(new Tally, [](Node* n) { delete n; }), "tally");
  ASSERT_EQ(inst.spec().inputs().size(), 1u);   // before bind: the declared ports only
  EXPECT_TRUE(inst.bind({}).empty());           // the default names `one`
  ASSERT_EQ(inst.spec().inputs().size(), 2u);
  EXPECT_EQ(inst.spec().inputs()[1].name, "one");
  EXPECT_EQ(inst.spec().inputs()[1].type, "*");
  EXPECT_FALSE(inst.spec().inputs()[1].required);
  // Binding again replaces the named ports, it does not add to them.
  EXPECT_TRUE(inst.bind({{"extra", ParamValue(std::vector<std::string>{"b", "a"})}}).empty());
  ASSERT_EQ(inst.spec().inputs().size(), 3u);
  EXPECT_EQ(inst.spec().inputs()[1].name, "b");
  EXPECT_EQ(inst.spec().inputs()[2].name, "a");
  EXPECT_EQ(inst.context().inputs().size(), 3u);
  EXPECT_EQ(inst.spec().find_input("one"), nullptr);
  inst.open();
  inst.set_input("a", std::make_shared<Objects>());
  inst.set_input("base", std::make_shared<HeadPoses>());
  inst.process();
  EXPECT_EQ(static_cast<Tally&>(inst.node()).seen, (std::vector<std::string>{"base", "a"}));
  EXPECT_THROW(inst.set_input("one", std::make_shared<Objects>()), RuntimeFailure);
  // A name that is a declared port is an error of the parameter.
  const auto errors = inst.bind({{"extra", ParamValue(std::vector<std::string>{"base"})}});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "extra: 'base' is already an input port (named twice, or declared)");
}

TEST(Params, InputPortsNeedAStringListOfPortNames) {
  Spec s;
  double d = 0;
  EXPECT_THROW(s.param(d, "d", "a number", 1.0).input_ports(), RuntimeFailure);
  std::vector<std::string> names;
  auto& p = s.param(names, "ports", "names", {}).input_ports();
  EXPECT_TRUE(p.names_input_ports());
  using L = std::vector<std::string>;
  EXPECT_EQ(p.check(ParamValue(L{"a", "b_2", "_c"})), "");
  EXPECT_EQ(p.check(ParamValue(L{"a", "b-c"})), "element 1: 'b-c' is not a port name (letters, digits and '_', not starting with a digit)");
  EXPECT_EQ(p.check(ParamValue(L{"9a"})), "element 0: '9a' is not a port name (letters, digits and '_', not starting with a digit)");
  EXPECT_EQ(p.check(ParamValue(L{"a", "b", "a"})), "element 2: the port 'a' is named twice");
}
