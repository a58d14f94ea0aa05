// Factory: node registration (classes, simple functions, plugins), manifests, tree registration
// and main-tree selection, scripting enums.
#include "tactex/executive/factory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/tree.hpp"

namespace tactex::bt {
namespace {

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size()))
    ++count;
  return count;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string loadErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const LoadError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a LoadError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a LoadError, nothing was thrown";
  return {};
}

std::string oneTree(const std::string& id, const std::string& body,
                    const std::string& root_attributes = "") {
  return "<root BTCPP_format=\"4\"" + root_attributes + ">\n<BehaviorTree ID=\"" + id + "\">" +
         body + "</BehaviorTree>\n</root>";
}

// ---- node classes ------------------------------------------------------------------------

class MoveTo : public ActionNode {
 public:
  MoveTo(const std::string& name, NodeConfig config) : ActionNode(name, std::move(config)) {}
  static PortList providedPorts() {
    return {Required(InputPort<double>("x", "target x [m]")),
            InputPort<int>("speed", "2", "speed level"), OutputPort<std::string>("report")};
  }

 private:
  NodeStatus tick() override {
    const double x = requireInput<double>("x");
    const int speed = requireInput<int>("speed");
    setOutput("report", "x=" + Value(x).toString() + " speed=" + std::to_string(speed));
    return NodeStatus::kSuccess;
  }
};

class IsPositive : public ConditionNode {
 public:
  IsPositive(const std::string& name, NodeConfig config) : ConditionNode(name, std::move(config)) {}
  static PortList providedPorts() { return {InputPort<int>("value")}; }

 private:
  NodeStatus tick() override {
    return requireInput<int>("value") > 0 ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

// A decorator that swaps SUCCESS and FAILURE, like Inverter.
class Negate : public DecoratorNode {
 public:
  Negate(const std::string& name, NodeConfig config) : DecoratorNode(name, std::move(config)) {}

 private:
  NodeStatus tick() override {
    const NodeStatus s = child()->executeTick();
    if (s == NodeStatus::kSuccess) return NodeStatus::kFailure;
    if (s == NodeStatus::kFailure) return NodeStatus::kSuccess;
    return s;
  }
};

// A control that ticks every child once and succeeds when all children succeeded.
class TickAll : public ControlNode {
 public:
  TickAll(const std::string& name, NodeConfig config) : ControlNode(name, std::move(config)) {}

 private:
  NodeStatus tick() override {
    bool all = true;
    for (TreeNode* child : children())
      all = child->executeTick() == NodeStatus::kSuccess && all;
    resetChildren();
    return all ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

class NoPorts : public ActionNode {
 public:
  NoPorts(const std::string& name, NodeConfig config) : ActionNode(name, std::move(config)) {}

 private:
  NodeStatus tick() override { return NodeStatus::kSuccess; }
};

enum class Color { kRed = 1, kGreen = 2, kBlue = 3 };

// ---- registerNodeType --------------------------------------------------------------------

TEST(FactoryRegistration, RegisterNodeTypeRecordsTheManifest) {
  Factory factory;
  factory.registerNodeType<MoveTo>("MoveTo", "drives to x");
  const NodeManifest& m = factory.manifests().at("MoveTo");
  EXPECT_EQ(m.id, "MoveTo");
  EXPECT_EQ(m.kind, NodeKind::kAction);
  EXPECT_EQ(m.description, "drives to x");
  EXPECT_FALSE(m.builtin);
  ASSERT_EQ(m.ports.size(), 3U);
  EXPECT_EQ(m.ports[0].name, "x");
  EXPECT_EQ(m.ports[0].direction, PortDirection::kInput);
  EXPECT_EQ(m.ports[0].type.name, "double");
  EXPECT_TRUE(m.ports[0].required);
  EXPECT_EQ(m.ports[0].description, "target x [m]");
  EXPECT_EQ(m.ports[1].name, "speed");
  EXPECT_EQ(m.ports[1].default_text, std::optional<std::string>("2"));
  EXPECT_FALSE(m.ports[1].required);
  EXPECT_EQ(m.ports[2].name, "report");
  EXPECT_EQ(m.ports[2].direction, PortDirection::kOutput);
  EXPECT_EQ(m.ports[2].type.name, "std::string");
}

TEST(FactoryRegistration, RegisteredTypeRunsInATree) {
  Factory factory;
  factory.registerNodeType<MoveTo>("MoveTo");
  Tree tree = factory.createTreeFromText(oneTree("Main", R"(<MoveTo x="1.5" report="{r}"/>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.rootBlackboard()->get("r"), Value("x=1.500000 speed=2"));
}

TEST(FactoryRegistration, KindFollowsTheBaseClass) {
  Factory factory;
  factory.registerNodeType<IsPositive>("IsPositive");
  factory.registerNodeType<Negate>("Negate");
  factory.registerNodeType<TickAll>("TickAll");
  factory.registerNodeType<NoPorts>("NoPorts");
  EXPECT_EQ(factory.manifests().at("IsPositive").kind, NodeKind::kCondition);
  EXPECT_EQ(factory.manifests().at("Negate").kind, NodeKind::kDecorator);
  EXPECT_EQ(factory.manifests().at("TickAll").kind, NodeKind::kControl);
  EXPECT_EQ(factory.manifests().at("NoPorts").kind, NodeKind::kAction);
  EXPECT_TRUE(factory.manifests().at("NoPorts").ports.empty());
}

TEST(FactoryRegistration, UserControlsAndDecoratorsRun) {
  Factory factory;
  factory.registerNodeType<IsPositive>("IsPositive");
  factory.registerNodeType<Negate>("Negate");
  factory.registerNodeType<TickAll>("TickAll");
  auto board = Blackboard::create();
  board->set("v", Value(5));
  Tree tree = factory.createTreeFromText(oneTree("Main", R"(<TickAll>
      <IsPositive value="{v}"/>
      <Negate><IsPositive value="-1"/></Negate>
    </TickAll>)"),
                                         board);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  board->set("v", Value(-5));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
  EXPECT_EQ(tree.nodeCount(), 4U);
}

// ---- simple actions and conditions -------------------------------------------------------

TEST(FactorySimpleNodes, ActionAndConditionFromFunctions) {
  Factory factory;
  int beeps = 0;
  factory.registerSimpleAction("Beep", [&beeps](TreeNode&) {
    ++beeps;
    return NodeStatus::kSuccess;
  });
  factory.registerSimpleCondition("IsOn",
                                  [](TreeNode& self) {
                                    return self.requireInput<bool>("flag") ? NodeStatus::kSuccess
                                                                           : NodeStatus::kFailure;
                                  },
                                  {InputPort<bool>("flag")});
  EXPECT_EQ(factory.manifests().at("Beep").kind, NodeKind::kAction);
  EXPECT_EQ(factory.manifests().at("IsOn").kind, NodeKind::kCondition);
  ASSERT_EQ(factory.manifests().at("IsOn").ports.size(), 1U);
  EXPECT_EQ(factory.manifests().at("IsOn").ports[0].name, "flag");

  factory.registerTreesFromText(R"(<root BTCPP_format="4">
<BehaviorTree ID="On"><Sequence><IsOn flag="true"/><Beep/></Sequence></BehaviorTree>
<BehaviorTree ID="Off"><Sequence><IsOn flag="false"/><Beep/></Sequence></BehaviorTree>
</root>)");
  Tree on = factory.createTree("On");
  Tree off = factory.createTree("Off");
  EXPECT_EQ(on.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(beeps, 1);
  EXPECT_EQ(off.tickOnce(), NodeStatus::kFailure);
  EXPECT_EQ(beeps, 1);
}

TEST(FactorySimpleNodes, SimpleNodeSeesItsOwnInstance) {
  Factory factory;
  std::vector<std::string> names;
  factory.registerSimpleAction("Who", [&names](TreeNode& self) {
    names.push_back(self.name());
    return NodeStatus::kSuccess;
  });
  Tree tree = factory.createTreeFromText(
      oneTree("Main", R"(<Sequence><Who name="first"/><Who name="second"/><Who/></Sequence>)"));
  tree.tickOnce();
  EXPECT_EQ(names, (std::vector<std::string>{"first", "second", "Who"}));
}

TEST(FactorySimpleNodes, RunningFromASimpleActionIsAnError) {
  Factory factory;
  factory.registerSimpleAction("Liar", [](TreeNode&) { return NodeStatus::kRunning; });
  Tree tree = factory.createTreeFromText(oneTree("Main", R"(<Liar name="liar"/>)"));
  try {
    tree.tickOnce();
    FAIL() << "a simple action returned RUNNING without error";
  } catch (const RuntimeError& e) {
    EXPECT_TRUE(contains(e.what(), "RUNNING")) << e.what();
    EXPECT_EQ(occurrences(e.what(), "'liar'"), 1U) << e.what();
  }
}

// The executive names the ticking node in front of what went wrong; an error that already
// names it (an undeclared port here) must not get the name twice.
TEST(FactorySimpleNodes, AnErrorInsideATickNamesTheNodeOnce) {
  Factory factory;
  factory.registerSimpleAction("Reader", [](TreeNode& self) {
    (void)self.getInput<int>("undeclared");
    return NodeStatus::kSuccess;
  });
  Tree tree = factory.createTreeFromText(
      oneTree("Main", R"(<Sequence><Reader name="reader"/></Sequence>)"));
  try {
    tree.tickOnce();
    FAIL() << "reading an undeclared port did not raise";
  } catch (const NodeExecutionError& e) {
    EXPECT_TRUE(contains(e.what(), "'undeclared'")) << e.what();
    EXPECT_EQ(occurrences(e.what(), "'reader'"), 1U) << e.what();
  }
}

TEST(FactorySimpleNodes, RunningFromASimpleConditionIsAnError) {
  Factory factory;
  factory.registerSimpleCondition("Unsure", [](TreeNode&) { return NodeStatus::kRunning; });
  Tree tree = factory.createTreeFromText(oneTree("Main", "<Unsure/>"));
  EXPECT_THROW(tree.tickOnce(), RuntimeError);
}

// ---- duplicates and bad registrations ----------------------------------------------------

TEST(FactoryRegistration, DuplicateRegistrationIsAnError) {
  Factory factory;
  factory.registerSimpleAction("Custom", [](TreeNode&) { return NodeStatus::kSuccess; });
  const std::string again = loadErrorOf([&] {
    factory.registerSimpleAction("Custom", [](TreeNode&) { return NodeStatus::kFailure; });
  });
  EXPECT_TRUE(contains(again, "Custom")) << again;
  const std::string builtin = loadErrorOf([&] { factory.registerNodeType<NoPorts>("Sequence"); });
  EXPECT_TRUE(contains(builtin, "Sequence")) << builtin;
  EXPECT_THROW(
      factory.registerSimpleCondition("Custom", [](TreeNode&) { return NodeStatus::kSuccess; }),
      LoadError);
  // The first registration is intact.
  Tree tree = factory.createTreeFromText(oneTree("Main", "<Sequence><Custom/></Sequence>"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

TEST(FactoryRegistration, UnregisterThenRegisterAgain) {
  Factory factory;
  factory.registerSimpleAction("Custom", [](TreeNode&) { return NodeStatus::kSuccess; });
  factory.unregisterNodeType("Custom");
  EXPECT_EQ(factory.manifests().count("Custom"), 0U);
  factory.registerSimpleAction("Custom", [](TreeNode&) { return NodeStatus::kFailure; });
  Tree tree = factory.createTreeFromText(oneTree("Main", "<Custom/>"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
}

TEST(FactoryRegistration, PortsMustHaveDistinctNames) {
  Factory factory;
  const std::string message = loadErrorOf([&] {
    factory.registerSimpleAction("Twice", [](TreeNode&) { return NodeStatus::kSuccess; },
                                 {InputPort<int>("p"), OutputPort<int>("p")});
  });
  EXPECT_TRUE(contains(message, "'p'")) << message;
  EXPECT_EQ(factory.manifests().count("Twice"), 0U);
}

TEST(FactoryRegistration, EmptyIdIsAnError) {
  Factory factory;
  EXPECT_THROW(factory.registerSimpleAction("", [](TreeNode&) { return NodeStatus::kSuccess; }),
               LoadError);
}

// ---- manifests ---------------------------------------------------------------------------

TEST(FactoryManifests, BuiltinsAreRegisteredAndMarked) {
  Factory factory;
  const auto& manifests = factory.manifests();
  const std::vector<std::pair<const char*, NodeKind>> expected{
      {"Sequence", NodeKind::kControl},          {"Fallback", NodeKind::kControl},
      {"ReactiveSequence", NodeKind::kControl},  {"Parallel", NodeKind::kControl},
      {"Inverter", NodeKind::kDecorator},        {"Repeat", NodeKind::kDecorator},
      {"AlwaysSuccess", NodeKind::kAction},      {"Script", NodeKind::kAction},
      {"ScriptCondition", NodeKind::kCondition}, {"SubTree", NodeKind::kSubTree},
  };
  for (const auto& [id, kind] : expected) {
    auto it = manifests.find(id);
    ASSERT_NE(it, manifests.end()) << id;
    EXPECT_EQ(it->second.kind, kind) << id;
    EXPECT_TRUE(it->second.builtin) << id;
  }
  const PortList& repeat = manifests.at("Repeat").ports;
  ASSERT_EQ(repeat.size(), 1U);
  EXPECT_EQ(repeat[0].name, "num_cycles");
  EXPECT_EQ(repeat[0].type.name, "int");
  EXPECT_TRUE(repeat[0].required);
  const PortList& parallel = manifests.at("Parallel").ports;
  auto success = std::find_if(parallel.begin(), parallel.end(),
                              [](const PortInfo& p) { return p.name == "success_count"; });
  ASSERT_NE(success, parallel.end());
  EXPECT_EQ(success->default_text, std::optional<std::string>("-1"));
}

TEST(FactoryManifests, UserTypesAppearInManifestsAndModel) {
  Factory factory;
  factory.registerNodeType<MoveTo>("MoveTo", "drives to x");
  EXPECT_FALSE(factory.manifests().at("MoveTo").builtin);
  const std::string model = factory.treeNodesModelXml();
  EXPECT_TRUE(contains(model, "TreeNodesModel")) << model;
  EXPECT_TRUE(contains(model, "ID=\"MoveTo\"")) << model;
  EXPECT_TRUE(contains(model, "name=\"speed\"")) << model;
  EXPECT_FALSE(contains(model, "ID=\"Sequence\"")) << "built-ins are left out by default";
  EXPECT_TRUE(contains(factory.treeNodesModelXml(true), "ID=\"Sequence\""));
}

// ---- trees -------------------------------------------------------------------------------

TEST(FactoryTrees, SeveralTreesInOneFactory) {
  Factory factory;
  factory.registerTreesFromText(oneTree("A", "<AlwaysSuccess/>"), "a.xml");
  factory.registerTreesFromText(oneTree("B", R"(<Inverter><SubTree ID="A"/></Inverter>)"), "b.xml");
  EXPECT_EQ(factory.registeredTrees(), (std::vector<std::string>{"A", "B"}));
  Tree a = factory.createTree("A");
  Tree b = factory.createTree("B");
  EXPECT_EQ(a.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(b.tickOnce(), NodeStatus::kFailure) << "B uses A, registered by another document";
}

TEST(FactoryTrees, EachCreateTreeIsAnIndependentInstance) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Counter", R"(<Script code="n := 1"/>)"));
  Tree first = factory.createTree("Counter");
  Tree second = factory.createTree("Counter");
  EXPECT_NE(first.rootBlackboard(), second.rootBlackboard());
  first.tickOnce();
  EXPECT_EQ(first.rootBlackboard()->get("n"), Value(1));
  EXPECT_EQ(second.rootBlackboard()->find("n"), nullptr);
}

TEST(FactoryTrees, CreateTreeUsesTheGivenBlackboard) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Main", R"(<Script code="out := in + 1"/>)"));
  auto board = Blackboard::create();
  board->set("in", Value(41));
  Tree tree = factory.createTree("Main", board);
  EXPECT_EQ(tree.rootBlackboard(), board);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(board->get("out").toInt(), 42);
}

TEST(FactoryTrees, CreateTreeByUnknownIdIsAnError) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Known", "<AlwaysSuccess/>"));
  const std::string message = loadErrorOf([&] { Tree tree = factory.createTree("Unknown"); });
  EXPECT_TRUE(contains(message, "Unknown")) << message;
  EXPECT_TRUE(contains(message, "Known")) << message;
}

TEST(FactoryTrees, RegisterTreesFromTextKeepsTheOriginInErrors) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Main", "<Nope/>"), "my_origin.xml");
  const std::string message = loadErrorOf([&] { Tree tree = factory.createTree("Main"); });
  EXPECT_TRUE(contains(message, "my_origin.xml:2")) << message;
}

TEST(FactoryTrees, CreateTreeFromTextReplacesTheRegisteredTrees) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Old", "<AlwaysFailure/>"));
  Tree tree = factory.createTreeFromText(oneTree("New", "<AlwaysSuccess/>"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(factory.registeredTrees(), std::vector<std::string>{"New"});
}

TEST(FactoryTrees, CreateTreeFromFile) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("tactex_factory_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream out(path);
    out << oneTree("FromFile", "<AlwaysSuccess/>");
  }
  Factory factory;
  Tree tree = factory.createTreeFromFile(path.string());
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(factory.registeredTrees(), std::vector<std::string>{"FromFile"});
  std::filesystem::remove(path);
}

TEST(FactoryTrees, ClearRegisteredTrees) {
  Factory factory;
  factory.registerTreesFromText(oneTree("A", "<AlwaysSuccess/>"));
  factory.clearRegisteredTrees();
  EXPECT_TRUE(factory.registeredTrees().empty());
  EXPECT_THROW((void)factory.mainTreeId(), LoadError);
  // The cleared IDs may be registered again.
  factory.registerTreesFromText(oneTree("A", "<AlwaysFailure/>"));
  EXPECT_EQ(factory.createMainTree().tickOnce(), NodeStatus::kFailure);
}

// ---- main tree ---------------------------------------------------------------------------

TEST(FactoryMainTree, TheOnlyTreeIsTheMainTree) {
  Factory factory;
  factory.registerTreesFromText(oneTree("Lonely", "<AlwaysSuccess/>"));
  EXPECT_EQ(factory.mainTreeId(), "Lonely");
}

TEST(FactoryMainTree, MainTreeToExecuteNamesIt) {
  Factory factory;
  factory.registerTreesFromText(R"(<root BTCPP_format="4" main_tree_to_execute="B">
<BehaviorTree ID="A"><AlwaysFailure/></BehaviorTree>
<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>)");
  EXPECT_EQ(factory.mainTreeId(), "B");
  EXPECT_EQ(factory.createMainTree().tickOnce(), NodeStatus::kSuccess);
}

TEST(FactoryMainTree, FirstDocumentDecides) {
  Factory factory;
  factory.registerTreesFromText(oneTree("A", "<AlwaysSuccess/>", " main_tree_to_execute=\"A\""));
  factory.registerTreesFromText(oneTree("B", "<AlwaysSuccess/>", " main_tree_to_execute=\"B\""));
  EXPECT_EQ(factory.mainTreeId(), "A");
}

// Only the first document's main_tree_to_execute counts: a later one does not name the main
// tree when the first named none.
TEST(FactoryMainTree, LaterDocumentDoesNotNameTheMainTree) {
  Factory factory;
  factory.registerTreesFromText(oneTree("A", "<AlwaysSuccess/>"));
  factory.registerTreesFromText(oneTree("B", "<AlwaysSuccess/>", " main_tree_to_execute=\"B\""));
  EXPECT_THROW((void)factory.mainTreeId(), LoadError);
}

TEST(FactoryMainTree, SeveralTreesWithoutMainTreeToExecuteIsAnError) {
  Factory factory;
  factory.registerTreesFromText(R"(<root BTCPP_format="4">
<BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>)",
                                "two.xml");
  const std::string message = loadErrorOf([&] { (void)factory.mainTreeId(); });
  EXPECT_TRUE(contains(message, "main_tree_to_execute")) << message;
  EXPECT_THROW({ Tree tree = factory.createMainTree(); }, LoadError);
}

TEST(FactoryMainTree, NoTreesIsAnError) {
  Factory factory;
  EXPECT_THROW((void)factory.mainTreeId(), LoadError);
}

// ---- scripting enums ---------------------------------------------------------------------

class FactoryEnums : public ::testing::Test {
 protected:
  void SetUp() override {
    factory_.registerScriptingEnum("RED", 1);
    factory_.registerScriptingEnum("GREEN", 2);
    factory_.registerScriptingEnum("BLUE", 3);
    factory_.registerSimpleAction("Paint",
                                  [this](TreeNode& self) {
                                    seen_.push_back(self.requireInput<Color>("color"));
                                    return NodeStatus::kSuccess;
                                  },
                                  {InputPort<Color>("color")});
  }
  Factory factory_;
  std::vector<Color> seen_;
};

TEST_F(FactoryEnums, ScriptsSeeEnumValues) {
  Tree tree = factory_.createTreeFromText(oneTree("Main", R"(<Sequence>
      <Script code="color := GREEN"/>
      <ScriptCondition code="color == GREEN &amp;&amp; BLUE - RED == 2"/>
    </Sequence>)"));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.rootBlackboard()->get("color").toInt(), 2);
}

TEST_F(FactoryEnums, EnumNamesShadowBlackboardEntries) {
  auto board = Blackboard::create();
  board->set("RED", Value(100));
  Tree tree = factory_.createTreeFromText(oneTree("Main", R"(<Script code="r := RED"/>)"), board);
  tree.tickOnce();
  EXPECT_EQ(board->get("r").toInt(), 1);
}

TEST_F(FactoryEnums, EnumTypedPortsAcceptNamesNumbersAndEntries) {
  auto board = Blackboard::create();
  Tree tree = factory_.createTreeFromText(oneTree("Main", R"(<Sequence>
      <Paint color="GREEN"/>
      <Paint color="3"/>
      <Script code="c := RED"/>
      <Paint color="{c}"/>
      <Script code="name := 'BLUE'"/>
      <Paint color="{name}"/>
    </Sequence>)"),
                                          board);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(seen_, (std::vector<Color>{Color::kGreen, Color::kBlue, Color::kRed, Color::kBlue}));
}

TEST_F(FactoryEnums, UnknownEnumNameInAPortFailsWhenRead) {
  Tree tree =
      factory_.createTreeFromText(oneTree("Main", R"(<Paint name="painter" color="PURPLE"/>)"));
  try {
    tree.tickOnce();
    FAIL() << "an unknown enum name was accepted";
  } catch (const RuntimeError& e) {
    EXPECT_TRUE(contains(e.what(), "color")) << e.what();
    EXPECT_TRUE(contains(e.what(), "PURPLE")) << e.what();
  }
}

TEST_F(FactoryEnums, RegisteringAnEnumTwice) {
  EXPECT_NO_THROW(factory_.registerScriptingEnum("RED", 1)) << "the same value again is fine";
  const std::string message = loadErrorOf([&] { factory_.registerScriptingEnum("RED", 7); });
  EXPECT_TRUE(contains(message, "RED")) << message;
  Tree tree = factory_.createTreeFromText(oneTree("Main", R"(<Script code="r := RED"/>)"));
  tree.tickOnce();
  EXPECT_EQ(tree.rootBlackboard()->get("r").toInt(), 1) << "the first value stays";
}

// ---- plugins -----------------------------------------------------------------------------

TEST(FactoryPlugins, MissingLibraryIsALoadError) {
  Factory factory;
  const std::string path = "/nonexistent/dir/libtactex_no_such_plugin.so";
  const std::string message = loadErrorOf([&] { factory.loadPlugin(path); });
  EXPECT_TRUE(contains(message, path)) << message;
}

TEST(FactoryPlugins, LibraryWithoutTheEntryPointIsALoadError) {
  Factory factory;
  const std::size_t before = factory.manifests().size();
  const std::string message = loadErrorOf([&] { factory.loadPlugin("libm.so.6"); });
  EXPECT_TRUE(contains(message, "libm.so.6")) << message;
  EXPECT_TRUE(contains(message, kPluginEntryPoint)) << message;
  EXPECT_EQ(factory.manifests().size(), before);
}

// The example plugin of the repository, when it was built next to this test binary.
TEST(FactoryPlugins, ExamplePluginRegistersItsNodes) {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  const auto plugin =
      exe.parent_path().parent_path() / "lib" / "libtactex_example_gripper_plugin.so";
  if (error || !std::filesystem::exists(plugin)) {
    GTEST_SKIP() << "example plugin not built at " << plugin;
  }
  Factory factory;
  factory.loadPlugin(plugin.string());
  ASSERT_EQ(factory.manifests().count("CloseGripper"), 1U);
  EXPECT_FALSE(factory.manifests().at("CloseGripper").builtin);
  Tree tree = factory.createTreeFromText(
      oneTree("Grip", R"(<CloseGripper target_width="0.03" width="{width}"/>)"));
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  EXPECT_NEAR(tree.rootBlackboard()->get("width").toReal(), 0.03, 1e-9);
}

}  // namespace
}  // namespace tactex::bt
