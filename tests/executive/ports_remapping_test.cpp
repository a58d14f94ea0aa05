// Ports: typed literals, defaults, {key} references, {=}, outputs, type checks between connected
// ports, and SubTree remapping (explicit, {=}, _autoremap, literals, <TreeNodesModel>).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/ports.hpp"
#include "tactex/executive/tree.hpp"

namespace tactex::bt {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Nodes that record what they read and write what the test asks them to.
class PortsFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    factory_.registerSimpleAction("ReadInt",
                                  [this](TreeNode& self) {
                                    int_seen_ = self.getInput<int>("value");
                                    return NodeStatus::kSuccess;
                                  },
                                  {InputPort<int>("value")});
    factory_.registerSimpleAction("ReadIntDefault",
                                  [this](TreeNode& self) {
                                    int_seen_ = self.getInput<int>("value");
                                    return NodeStatus::kSuccess;
                                  },
                                  {InputPort<int>("value", "42", "a number with a default")});
    factory_.registerSimpleAction(
        "ReadKeyDefault",
        [this](TreeNode& self) {
          int_seen_ = self.getInput<int>("value");
          return NodeStatus::kSuccess;
        },
        {InputPort<int>("value", "{fallback}", "a number read from 'fallback' by default")});
    factory_.registerSimpleAction("ReadDouble",
                                  [this](TreeNode& self) {
                                    double_seen_ = self.getInput<double>("value");
                                    return NodeStatus::kSuccess;
                                  },
                                  {InputPort<double>("value", "0.5", "a real with a default")});
    factory_.registerSimpleAction("ReadAny",
                                  [this](TreeNode& self) {
                                    raw_seen_ = self.getInputValue("value");
                                    return NodeStatus::kSuccess;
                                  },
                                  {InputPort("value")});
    factory_.registerSimpleAction("WriteInt",
                                  [](TreeNode& self) {
                                    self.setOutput("out", 5);
                                    return NodeStatus::kSuccess;
                                  },
                                  {OutputPort<int>("out")});
    factory_.registerSimpleAction("WriteString",
                                  [](TreeNode& self) {
                                    self.setOutput("out", std::string("12"));
                                    return NodeStatus::kSuccess;
                                  },
                                  {OutputPort<std::string>("out")});
    factory_.registerSimpleAction("WriteDouble",
                                  [](TreeNode& self) {
                                    self.setOutput("out", 1.25);
                                    return NodeStatus::kSuccess;
                                  },
                                  {OutputPort<double>("out")});
    factory_.registerSimpleAction("IncrementInOut",
                                  [](TreeNode& self) {
                                    self.setOutput("counter",
                                                   self.requireInput<int>("counter") + 1);
                                    return NodeStatus::kSuccess;
                                  },
                                  {BidirectionalPort<int>("counter")});
  }

  // Loads "<root>...</root>" under the given origin and builds its main tree.
  Tree build(const std::string& xml, const std::string& origin = "ports.xml",
             Blackboard::Ptr board = nullptr) {
    factory_.registerTreesFromText(xml, origin);
    return factory_.createMainTree(std::move(board));
  }

  // The LoadError message of loading and building xml; empty (and a test failure) otherwise.
  std::string loadError(const std::string& xml, const std::string& origin = "ports.xml") {
    try {
      factory_.registerTreesFromText(xml, origin);
      Tree tree = factory_.createMainTree();
    } catch (const LoadError& e) {
      return e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "expected a LoadError, got: " << e.what();
      return {};
    }
    ADD_FAILURE() << "the tree loaded without error";
    return {};
  }

  static std::string single(const std::string& body) {
    return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
           "\n</BehaviorTree>\n</root>";
  }

  Factory factory_;
  std::optional<int> int_seen_;
  std::optional<double> double_seen_;
  Value raw_seen_;
};

// ---- literals ----------------------------------------------------------------------------

TEST_F(PortsFixture, TypedLiteralIsParsedIntoThePortType) {
  Tree tree = build(single(R"(<ReadInt value="17"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(int_seen_, 17);
}

TEST_F(PortsFixture, BadIntegerLiteralIsALoadErrorNamingFileLineAndPort) {
  // Line 3 of the text holds the node.
  const std::string message = loadError(single(R"(<ReadInt value="abc"/>)"), "literal.xml");
  EXPECT_TRUE(contains(message, "literal.xml:3")) << message;
  EXPECT_TRUE(contains(message, "value")) << message;
  EXPECT_TRUE(contains(message, "abc")) << message;
  EXPECT_TRUE(contains(message, "int")) << message;
}

TEST_F(PortsFixture, FractionalLiteralForAnIntPortIsALoadError) {
  const std::string message = loadError(single(R"(<ReadInt value="2.5"/>)"));
  EXPECT_TRUE(contains(message, "ports.xml:3")) << message;
  EXPECT_TRUE(contains(message, "value")) << message;
}

TEST_F(PortsFixture, UntypedPortKeepsTheText) {
  Tree tree = build(single(R"(<ReadAny value="007"/>)"));
  tree.tickOnce();
  EXPECT_EQ(raw_seen_, Value("007"));
}

TEST_F(PortsFixture, UnsetPortWithoutDefaultReadsNothing) {
  Tree tree = build(single(R"(<ReadInt/>)"));
  int_seen_ = 99;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_FALSE(int_seen_.has_value());
}

// ---- defaults ----------------------------------------------------------------------------

TEST_F(PortsFixture, DefaultIsUsedWhenTheAttributeIsAbsent) {
  Tree tree = build(single(R"(<Sequence><ReadIntDefault/><ReadDouble/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(int_seen_, 42);
  ASSERT_TRUE(double_seen_.has_value());
  EXPECT_DOUBLE_EQ(*double_seen_, 0.5);
}

TEST_F(PortsFixture, AttributeOverridesTheDefault) {
  Tree tree = build(single(R"(<ReadIntDefault value="-3"/>)"));
  tree.tickOnce();
  EXPECT_EQ(int_seen_, -3);
}

TEST_F(PortsFixture, DefaultMayBeABlackboardReference) {
  auto board = Blackboard::create();
  board->set("fallback", Value(8));
  Tree tree = build(single(R"(<ReadKeyDefault/>)"), "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 8);
}

// A default "{key}" is a remapping like one written in the XML, but its entry is not created
// when the tree is built (only ports present in the XML are).
TEST_F(PortsFixture, DefaultReferenceCreatesNoEntryAtBuildTime) {
  Tree tree = build(single(R"(<ReadKeyDefault/>)"));
  EXPECT_EQ(tree.rootBlackboard()->find("fallback"), nullptr);
}

// ---- references --------------------------------------------------------------------------

TEST_F(PortsFixture, ReferenceReadsTheBlackboard) {
  auto board = Blackboard::create();
  board->set("k", Value(7));
  Tree tree = build(single(R"(<ReadInt value="{k}"/>)"), "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 7);
  board->set("k", Value(8));
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 8) << "references are read on every tick";
}

TEST_F(PortsFixture, ReferenceToTextIsParsedIntoThePortType) {
  auto board = Blackboard::create();
  board->set("k", Value("21"));
  Tree tree = build(single(R"(<ReadInt value="{k}"/>)"), "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 21);
}

TEST_F(PortsFixture, EqualsShorthandUsesThePortNameAsKey) {
  auto board = Blackboard::create();
  board->set("value", Value(31));
  Tree tree = build(single(R"(<ReadInt value="{=}"/>)"), "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 31);
}

TEST_F(PortsFixture, AtReferenceFromInsideASubtreeReadsTheRoot) {
  auto board = Blackboard::create();
  board->set("top", Value(64));
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>
  <BehaviorTree ID="Inner"><ReadInt value="{@top}"/></BehaviorTree>
</root>)",
                    "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 64);
}

TEST_F(PortsFixture, ReferenceToAnEntryWithoutValueReadsNothing) {
  Tree tree = build(single(R"(<ReadInt value="{nothing_yet}"/>)"));
  int_seen_ = 1;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_FALSE(int_seen_.has_value());
}

// ---- outputs -----------------------------------------------------------------------------

TEST_F(PortsFixture, OutputWritesTheReferencedEntry) {
  Tree tree = build(single(R"(<Sequence><WriteInt out="{r}"/><ReadInt value="{r}"/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.rootBlackboard()->get("r"), Value(5));
  EXPECT_EQ(int_seen_, 5);
}

TEST_F(PortsFixture, OutputWithEqualsShorthand) {
  Tree tree = build(single(R"(<WriteDouble out="{=}"/>)"));
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get("out"), Value(1.25));
}

TEST_F(PortsFixture, BidirectionalPortReadsAndWrites) {
  auto board = Blackboard::create();
  board->set("n", Value(1));
  Tree tree = build(single(R"(<IncrementInOut counter="{n}"/>)"), "ports.xml", board);
  tree.tickOnce();
  tree.tickOnce();
  EXPECT_EQ(board->get("n"), Value(3));
}

// A literal on an output port is checked against the port type like any literal; one that
// parses builds, but writing to it fails: outputs need a {key}.
TEST_F(PortsFixture, OutputToALiteralFailsWhenWritten) {
  Tree tree = build(single(R"(<WriteInt out="5"/>)"));
  try {
    tree.tickOnce();
    FAIL() << "setOutput on a literal port succeeded";
  } catch (const RuntimeError& e) {
    EXPECT_TRUE(contains(e.what(), "out")) << e.what();
  }
}

TEST_F(PortsFixture, OutputLiteralOfTheWrongTypeIsALoadError) {
  const std::string message = loadError(single(R"(<WriteInt out="literal"/>)"));
  EXPECT_TRUE(contains(message, "ports.xml:3")) << message;
  EXPECT_TRUE(contains(message, "out")) << message;
}

// ---- type checks between connected ports -------------------------------------------------

TEST_F(PortsFixture, IntOutputIntoDoubleInputIsALoadError) {
  const std::string message = loadError(
      single("<Sequence>\n<WriteInt out=\"{k}\"/>\n<ReadDouble value=\"{k}\"/>\n</Sequence>"),
      "mismatch.xml");
  EXPECT_TRUE(contains(message, "mismatch.xml:5")) << message;
  EXPECT_TRUE(contains(message, "k")) << message;
  EXPECT_TRUE(contains(message, "int")) << message;
  EXPECT_TRUE(contains(message, "double")) << message;
}

TEST_F(PortsFixture, DoubleInputThenIntOutputIsALoadError) {
  const std::string message =
      loadError(single(R"(<Sequence><ReadDouble value="{k}"/><WriteInt out="{k}"/></Sequence>)"));
  EXPECT_TRUE(contains(message, "ports.xml:3")) << message;
}

TEST_F(PortsFixture, StringEntryMayFeedAnIntPort) {
  Tree tree =
      build(single(R"(<Sequence><WriteString out="{k}"/><ReadInt value="{k}"/></Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(int_seen_, 12);
}

TEST_F(PortsFixture, UntypedPortConnectsToAnyType) {
  Tree tree = build(single(R"(<Sequence><WriteInt out="{k}"/><ReadAny value="{k}"/></Sequence>)"));
  tree.tickOnce();
  EXPECT_EQ(raw_seen_, Value(5));
}

TEST_F(PortsFixture, SameTypeOnBothSidesIsFine) {
  EXPECT_NO_THROW(build(single(
      R"(<Sequence><WriteInt out="{k}"/><ReadInt value="{k}"/><ReadIntDefault value="{k}"/></Sequence>)")));
}

// ---- entries created at build time -------------------------------------------------------

TEST_F(PortsFixture, ReferencedEntriesExistEmptyAfterBuild) {
  Tree tree = build(single(R"(<Sequence><ReadInt value="{a}"/><WriteInt out="{b}"/>
<ReadInt value="7"/></Sequence>)"));
  const auto& board = tree.rootBlackboard();
  for (const char* key : {"a", "b"}) {
    Blackboard::Entry* entry = board->find(key);
    ASSERT_NE(entry, nullptr) << key;
    EXPECT_TRUE(entry->value.empty()) << key;
    EXPECT_EQ(entry->type.name, "int") << key;
  }
  EXPECT_EQ(board->keys(), (std::vector<std::string>{"a", "b"})) << "literals create no entry";
}

// ---- SubTree remapping -------------------------------------------------------------------

const char* const kInnerWrites = R"(
  <BehaviorTree ID="Inner"><WriteInt out="{inner_key}"/></BehaviorTree>)";

TEST_F(PortsFixture, SubtreeExplicitRemapping) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" inner_key="{outer_key}"/></BehaviorTree>)") +
                    kInnerWrites + "\n</root>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.rootBlackboard()->get("outer_key"), Value(5));
  ASSERT_EQ(tree.subtrees().size(), 2U);
  EXPECT_TRUE(tree.subtrees()[1].blackboard->keys().empty());
  EXPECT_EQ(tree.rootBlackboard()->find("inner_key"), nullptr);
}

TEST_F(PortsFixture, SubtreeEqualsShorthand) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" inner_key="{=}"/></BehaviorTree>)") +
                    kInnerWrites + "\n</root>");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get("inner_key"), Value(5));
  EXPECT_TRUE(tree.subtrees()[1].blackboard->keys().empty());
}

TEST_F(PortsFixture, SubtreeWithoutRemappingIsIsolated) {
  auto board = Blackboard::create();
  board->set("inner_key", Value(1));
  Tree tree = build(std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>)") +
                        kInnerWrites + "\n</root>",
                    "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(board->get("inner_key"), Value(1)) << "the parent entry must be untouched";
  EXPECT_EQ(tree.subtrees()[1].blackboard->get("inner_key"), Value(5));
}

TEST_F(PortsFixture, SubtreeAutoremapSharesPublicKeysOnly) {
  auto board = Blackboard::create();
  board->set("input", Value(4));
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" _autoremap="true"/></BehaviorTree>
  <BehaviorTree ID="Inner">
    <Sequence>
      <ReadInt value="{input}"/>
      <WriteInt out="{result}"/>
      <WriteInt out="{_scratch}"/>
    </Sequence>
  </BehaviorTree>
</root>)",
                    "ports.xml", board);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(int_seen_, 4);
  EXPECT_EQ(board->get("result"), Value(5));
  EXPECT_EQ(board->find("_scratch"), nullptr) << "private keys stay in the subtree";
  EXPECT_EQ(tree.subtrees()[1].blackboard->get("_scratch"), Value(5));
}

TEST_F(PortsFixture, SubtreeLiteralsAreTyped) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Inner" name="ints" factor="3" label="abc"/>
      <SubTree ID="Inner" name="reals" factor="0.5" label="1e2"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner"><ReadAny value="{factor}"/></BehaviorTree>
</root>)");
  ASSERT_EQ(tree.subtrees().size(), 3U);
  const auto& ints = tree.subtrees()[1].blackboard;
  const auto& reals = tree.subtrees()[2].blackboard;
  ASSERT_EQ(ints->get("factor").kind(), Value::Kind::kInt);
  EXPECT_EQ(ints->get("factor").asIntUnchecked(), 3);
  EXPECT_EQ(ints->get("label"), Value("abc"));
  ASSERT_EQ(reals->get("factor").kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(reals->get("factor").asRealUnchecked(), 0.5);
  ASSERT_EQ(reals->get("label").kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(reals->get("label").asRealUnchecked(), 100.0);
  // Literals are set in the subtree's own blackboard, never the parent's.
  EXPECT_EQ(tree.rootBlackboard()->find("factor"), nullptr);
  tree.tickOnce();
  EXPECT_EQ(raw_seen_, Value(0.5)) << "the last subtree read its own factor";
}

TEST_F(PortsFixture, SubtreeLiteralIsNotForwardedByAutoremap) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" _autoremap="true" factor="3"/></BehaviorTree>
  <BehaviorTree ID="Inner"><ReadInt value="{factor}"/></BehaviorTree>
</root>)");
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 3);
  EXPECT_EQ(tree.rootBlackboard()->find("factor"), nullptr);
  EXPECT_EQ(tree.subtrees()[1].blackboard->get("factor"), Value(3));
}

TEST_F(PortsFixture, SubtreeScriptWritesThroughARemapping) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" x="{outer_x}"/></BehaviorTree>
  <BehaviorTree ID="Inner"><Script code="x := 'written'"/></BehaviorTree>
</root>)");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get("outer_x"), Value("written"));
  EXPECT_TRUE(tree.subtrees()[1].blackboard->keys().empty());
}

TEST_F(PortsFixture, SubtreeReferenceEntriesAreCreatedInTheParent) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" x="{outer}"/></BehaviorTree>
  <BehaviorTree ID="Inner"><ReadInt value="{x}"/></BehaviorTree>
</root>)");
  Blackboard::Entry* entry = tree.rootBlackboard()->find("outer");
  ASSERT_NE(entry, nullptr);
  EXPECT_TRUE(entry->value.empty());
  EXPECT_TRUE(tree.subtrees()[1].blackboard->keys().empty());
}

TEST_F(PortsFixture, SubtreeRemappingKeepsTypeChecks) {
  const std::string message = loadError(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <WriteInt out="{shared}"/>
      <SubTree ID="Inner" x="{shared}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner"><ReadDouble value="{x}"/></BehaviorTree>
</root>)");
  EXPECT_TRUE(contains(message, "ports.xml:8")) << message;
  EXPECT_TRUE(contains(message, "int")) << message;
  EXPECT_TRUE(contains(message, "double")) << message;
}

const char* const kModelTrees = R"(
  <BehaviorTree ID="Inner">
    <Sequence>
      <ReadInt value="{factor}"/>
      <WriteInt out="{result}"/>
    </Sequence>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Inner">
      <input_port name="factor" default="7"/>
      <output_port name="result" default="{res}"/>
    </SubTree>
  </TreeNodesModel>
</root>)";

TEST_F(PortsFixture, SubtreeModelDefaultsApply) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>)") +
                    kModelTrees);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(int_seen_, 7);
  EXPECT_EQ(tree.subtrees()[1].blackboard->get("factor"), Value(7));
  EXPECT_EQ(tree.rootBlackboard()->get("res"), Value(5)) << "a {key} default is a remapping";
}

TEST_F(PortsFixture, SubtreeAttributesOverrideModelDefaults) {
  Tree tree = build(std::string(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" factor="9" result="{mine}"/></BehaviorTree>)") +
                    kModelTrees);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 9);
  EXPECT_EQ(tree.rootBlackboard()->get("mine"), Value(5));
  EXPECT_EQ(tree.rootBlackboard()->find("res"), nullptr);
}

TEST_F(PortsFixture, MandatoryModelPortMustBeRemapped) {
  const std::string message = loadError(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <SubTree ID="Inner" factor="2"/>
  </BehaviorTree>
  <BehaviorTree ID="Inner"><ReadInt value="{target}"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Inner">
      <input_port name="factor" default="1"/>
      <input_port name="target"/>
    </SubTree>
  </TreeNodesModel>
</root>)",
                                        "model.xml");
  EXPECT_TRUE(contains(message, "model.xml:3")) << message;
  EXPECT_TRUE(contains(message, "target")) << message;
  EXPECT_TRUE(contains(message, "Inner")) << message;
}

TEST_F(PortsFixture, EmptyModelDefaultCountsAsMandatory) {
  const std::string message = loadError(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner"/></BehaviorTree>
  <BehaviorTree ID="Inner"><AlwaysSuccess/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Inner"><input_port name="goal" default=""/></SubTree>
  </TreeNodesModel>
</root>)");
  EXPECT_TRUE(contains(message, "goal")) << message;
}

TEST_F(PortsFixture, AutoremapSkipsTheMandatoryModelCheck) {
  auto board = Blackboard::create();
  board->set("target", Value(11));
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Inner" _autoremap="true"/></BehaviorTree>
  <BehaviorTree ID="Inner"><ReadInt value="{target}"/></BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Inner"><input_port name="target"/></SubTree>
  </TreeNodesModel>
</root>)",
                    "ports.xml", board);
  tree.tickOnce();
  EXPECT_EQ(int_seen_, 11);
}

TEST_F(PortsFixture, NestedSubtreesRemapLevelByLevel) {
  Tree tree = build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><SubTree ID="Middle" m="{top}"/></BehaviorTree>
  <BehaviorTree ID="Middle"><SubTree ID="Leaf" l="{m}"/></BehaviorTree>
  <BehaviorTree ID="Leaf"><WriteInt out="{l}"/></BehaviorTree>
</root>)");
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get("top"), Value(5));
  ASSERT_EQ(tree.subtrees().size(), 3U);
  EXPECT_TRUE(tree.subtrees()[1].blackboard->keys().empty());
  EXPECT_TRUE(tree.subtrees()[2].blackboard->keys().empty());
}

}  // namespace
}  // namespace tactex::bt
