// Loading XML: every problem is a LoadError that names the file and line and says what was
// expected; includes, several trees per file and the accepted spellings of nodes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"

namespace tactex::bt {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("tactex_loader_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  // Writes text to a file below the directory and returns its full path.
  std::string write(const std::string& relative, const std::string& text) const {
    const fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
    return file.string();
  }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// The LoadError message of action(); records a failure if nothing or something else is thrown.
std::string loadErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const LoadError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a LoadError, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected a LoadError, but nothing was thrown";
  return {};
}

// Success when message contains every part; otherwise names the missing ones.
::testing::AssertionResult containsAll(const std::string& message,
                                       std::initializer_list<const char*> parts) {
  std::string missing;
  for (const char* part : parts) {
    if (!contains(message, part)) missing += std::string(" '") + part + "'";
  }
  if (missing.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "missing" << missing << " in: " << message;
}

// "<root>" on line 1, "<BehaviorTree ID="Main">" on line 2, body from line 3.
std::string mainTree(const std::string& body) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
         "\n</BehaviorTree>\n</root>\n";
}

class LoaderErrors : public ::testing::Test {
 protected:
  // Registers xml under origin and builds Main.
  std::string buildError(const std::string& xml, const std::string& origin) {
    return loadErrorOf([&] {
      factory_.registerTreesFromText(xml, origin);
      Tree tree = factory_.createTree("Main");
    });
  }

  Factory factory_;
};

// ---- XML syntax --------------------------------------------------------------------------

TEST_F(LoaderErrors, MalformedXmlInAFileNamesTheFileAndLine) {
  TempDir dir;
  const std::string path = dir.write("broken.xml", R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
  </BehaviorTree>
</root>
)");
  const std::string message = loadErrorOf([&] { factory_.registerTreesFromFile(path); });
  const std::string prefix = path + ":";
  ASSERT_TRUE(contains(message, prefix)) << message;
  const int line = std::atoi(message.c_str() + message.find(prefix) + prefix.size());
  EXPECT_GE(line, 2) << message;
  EXPECT_LE(line, 6) << message;
  EXPECT_TRUE(contains(message, "XML")) << message;
  EXPECT_TRUE(factory_.registeredTrees().empty());
}

TEST_F(LoaderErrors, MalformedXmlFromTextNamesTheOrigin) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main>\n</root>",
                                   "inline.xml");
  });
  EXPECT_TRUE(containsAll(message, {"inline.xml:", "XML"}));
}

TEST_F(LoaderErrors, MissingFileIsALoadError) {
  TempDir dir;
  const std::string path = (dir.path() / "absent.xml").string();
  const std::string message = loadErrorOf([&] { factory_.registerTreesFromFile(path); });
  EXPECT_TRUE(contains(message, path)) << message;
}

TEST_F(LoaderErrors, TopElementMustBeRoot) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(
        "<tree BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree></tree>",
        "top.xml");
  });
  EXPECT_TRUE(containsAll(message, {"top.xml:1", "<root"}));
}

TEST_F(LoaderErrors, UnexpectedElementUnderRoot) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText("<root BTCPP_format=\"4\">\n<Tree ID=\"Main\"/>\n</root>",
                                   "odd.xml");
  });
  EXPECT_TRUE(containsAll(message, {"odd.xml:2", "Tree", "BehaviorTree"}));
}

// ---- BTCPP_format ------------------------------------------------------------------------

TEST_F(LoaderErrors, FormatThreeIsRejected) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(
        "<root BTCPP_format=\"3\">\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
        "</root>",
        "v3.xml");
  });
  EXPECT_TRUE(containsAll(message, {"v3.xml:1", "BTCPP_format", "\"3\"", "4"}));
  EXPECT_TRUE(factory_.registeredTrees().empty());
}

TEST_F(LoaderErrors, MissingFormatIsAccepted) {
  factory_.registerTreesFromText(
      "<root>\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n</root>", "nofmt.xml");
  Tree tree = factory_.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

// ---- node types --------------------------------------------------------------------------

TEST_F(LoaderErrors, UnknownNodeSuggestsTheClosestName) {
  const std::string message =
      buildError(mainTree("<Sequnce>\n<AlwaysSuccess/>\n</Sequnce>"), "typo.xml");
  EXPECT_TRUE(containsAll(message, {"typo.xml:3", "Sequnce", "did you mean", "'Sequence'"}));
}

TEST_F(LoaderErrors, UnknownExplicitActionSuggestsTheClosestName) {
  const std::string message = buildError(mainTree("<Action ID=\"AlwaysSucess\"/>"), "typo.xml");
  EXPECT_TRUE(
      containsAll(message, {"typo.xml:3", "AlwaysSucess", "did you mean", "'AlwaysSuccess'"}));
}

TEST_F(LoaderErrors, UnknownNodeFarFromAnyNameHasNoSuggestion) {
  const std::string message = buildError(mainTree("<Zzzzzzzzzzzzzzzz/>"), "far.xml");
  EXPECT_TRUE(containsAll(message, {"far.xml:3", "Zzzzzzzzzzzzzzzz"}));
  EXPECT_FALSE(contains(message, "did you mean")) << message;
}

TEST_F(LoaderErrors, TreeIdUsedAsNodeSuggestsSubTree) {
  const std::string message = buildError(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<Helper/>\n</BehaviorTree>\n"
      "<BehaviorTree ID=\"Helper\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "use.xml");
  EXPECT_TRUE(containsAll(message, {"use.xml:3", "Helper", "SubTree"}));
}

TEST_F(LoaderErrors, ExplicitAndCompactFormsAreBothAccepted) {
  factory_.registerSimpleCondition("IsReady", [](TreeNode&) { return NodeStatus::kSuccess; });
  factory_.registerTreesFromText(mainTree(R"(<Control ID="Sequence">
  <Action ID="AlwaysSuccess"/>
  <AlwaysSuccess/>
  <Condition ID="IsReady"/>
  <IsReady/>
  <Decorator ID="Inverter"><AlwaysFailure/></Decorator>
  <Inverter><Action ID="AlwaysFailure"/></Inverter>
</Control>)"),
                                 "forms.xml");
  Tree tree = factory_.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  std::vector<std::string> ids;
  tree.visitNodes([&ids](TreeNode& node) { ids.push_back(node.registrationId()); });
  EXPECT_EQ(ids, (std::vector<std::string>{"Sequence", "AlwaysSuccess", "AlwaysSuccess", "IsReady",
                                           "IsReady", "Inverter", "AlwaysFailure", "Inverter",
                                           "AlwaysFailure"}));
}

TEST_F(LoaderErrors, CompactFormMustNotHaveAnId) {
  const std::string message =
      buildError(mainTree("<AlwaysSuccess ID=\"AlwaysSuccess\"/>"), "id.xml");
  EXPECT_TRUE(containsAll(message, {"id.xml:3", "ID"}));
}

TEST_F(LoaderErrors, ExplicitFormNeedsAnId) {
  const std::string message = buildError(mainTree("<Action/>"), "noid.xml");
  EXPECT_TRUE(containsAll(message, {"noid.xml:3", "ID"}));
}

TEST_F(LoaderErrors, ChildCountsAreChecked) {
  EXPECT_TRUE(containsAll(
      buildError(mainTree("<Inverter>\n<AlwaysSuccess/>\n<AlwaysSuccess/>\n</Inverter>"),
                 "dec.xml"),
      {"dec.xml:3", "Inverter", "one"}));
  factory_.clearRegisteredTrees();
  EXPECT_TRUE(
      containsAll(buildError(mainTree("<Sequence/>"), "ctl.xml"), {"ctl.xml:3", "Sequence"}));
  factory_.clearRegisteredTrees();
  EXPECT_TRUE(containsAll(
      buildError(mainTree("<AlwaysSuccess>\n<AlwaysFailure/>\n</AlwaysSuccess>"), "leaf.xml"),
      {"leaf.xml:3", "AlwaysSuccess"}));
}

TEST_F(LoaderErrors, BehaviorTreeNeedsExactlyOneRoot) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<AlwaysSuccess/>\n"
        "<AlwaysFailure/>\n</BehaviorTree>\n</root>",
        "two.xml");
  });
  EXPECT_TRUE(containsAll(message, {"two.xml:2", "Main", "exactly one"}));
}

// ---- ports -------------------------------------------------------------------------------

TEST_F(LoaderErrors, UnknownPortAttribute) {
  const std::string message =
      buildError(mainTree("<Sequence>\n<Repeat num_cycles=\"2\" num_cycle=\"3\">\n"
                          "<AlwaysSuccess/>\n</Repeat>\n</Sequence>"),
                 "port.xml");
  // The message names the bad attribute and lists the ports that exist.
  EXPECT_TRUE(containsAll(message, {"port.xml:4", "num_cycle'", "num_cycles"}));
}

TEST_F(LoaderErrors, UnknownPortOnANodeWithoutPorts) {
  const std::string message = buildError(mainTree("<AlwaysSuccess colour=\"red\"/>"), "port.xml");
  EXPECT_TRUE(containsAll(message, {"port.xml:3", "colour"}));
}

TEST_F(LoaderErrors, UnderscoreAttributesAreNotPorts) {
  factory_.registerTreesFromText(mainTree("<AlwaysSuccess _description=\"for tools\"/>"), "u.xml");
  EXPECT_NO_THROW({ Tree tree = factory_.createTree("Main"); });
}

TEST_F(LoaderErrors, MissingRequiredPortOfABuiltin) {
  const std::string message =
      buildError(mainTree("<Repeat>\n<AlwaysSuccess/>\n</Repeat>"), "required.xml");
  EXPECT_TRUE(containsAll(message, {"required.xml:3", "num_cycles"}));
}

TEST_F(LoaderErrors, MissingRequiredPortOfAUserNode) {
  factory_.registerSimpleAction(
      "GoTo", [](TreeNode&) { return NodeStatus::kSuccess; },
      {Required(InputPort<int>("target", "where to go")), InputPort<int>("speed")});
  const std::string message =
      buildError(mainTree("<Sequence>\n<GoTo speed=\"3\"/>\n</Sequence>"), "goto.xml");
  EXPECT_TRUE(containsAll(message, {"goto.xml:4", "target", "int"}));
}

TEST_F(LoaderErrors, LiteralOfTheWrongType) {
  const std::string message =
      buildError(mainTree("<Repeat num_cycles=\"many\">\n<AlwaysSuccess/>\n</Repeat>"), "type.xml");
  EXPECT_TRUE(containsAll(message, {"type.xml:3", "num_cycles", "many", "int"}));
}

TEST_F(LoaderErrors, ConnectedPortsOfDifferentTypes) {
  factory_.registerSimpleAction("EmitReal",
                                [](TreeNode& self) {
                                  self.setOutput("out", 2.5);
                                  return NodeStatus::kSuccess;
                                },
                                {OutputPort<double>("out")});
  const std::string message = buildError(mainTree(R"(<Sequence>
<EmitReal out="{n}"/>
<Repeat num_cycles="{n}">
<AlwaysSuccess/>
</Repeat>
</Sequence>)"),
                                         "conn.xml");
  EXPECT_TRUE(containsAll(message, {"conn.xml:5", "num_cycles", "double", "int"}));
}

// ---- scripts -----------------------------------------------------------------------------

TEST_F(LoaderErrors, ScriptSyntaxErrorInCode) {
  const std::string message =
      buildError(mainTree("<Sequence>\n<Script code=\"a := 5 $ 3\"/>\n</Sequence>"), "script.xml");
  EXPECT_TRUE(containsAll(message, {"script.xml:4", "column 8"}));
}

TEST_F(LoaderErrors, ScriptSyntaxErrorInScriptCondition) {
  const std::string message =
      buildError(mainTree("<ScriptCondition code=\"(1 + 2\"/>"), "script.xml");
  EXPECT_TRUE(containsAll(message, {"script.xml:3", "column"}));
}

TEST_F(LoaderErrors, ScriptSyntaxErrorInSkipIf) {
  const std::string message =
      buildError(mainTree("<AlwaysSuccess _skipIf=\"x == == 1\"/>"), "skip.xml");
  EXPECT_TRUE(containsAll(message, {"skip.xml:3", "_skipIf", "column 6"}));
}

TEST_F(LoaderErrors, ScriptSyntaxErrorInAPostCondition) {
  const std::string message =
      buildError(mainTree("<AlwaysSuccess _onSuccess=\"done :=\"/>"), "post.xml");
  EXPECT_TRUE(containsAll(message, {"post.xml:3", "_onSuccess", "column"}));
}

TEST_F(LoaderErrors, UndefinedVariableIsARuntimeErrorOnTheFirstTick) {
  factory_.registerTreesFromText(
      mainTree(
          "<Sequence>\n<Script name=\"reader\" code=\"y := undefined_var + 1\"/>\n</Sequence>"),
      "undef.xml");
  Tree tree = factory_.createTree("Main");  // building is fine: the key may appear later
  try {
    tree.tickOnce();
    FAIL() << "reading an undefined variable succeeded";
  } catch (const RuntimeError& e) {
    EXPECT_TRUE(containsAll(e.what(), {"undefined_var", "reader", "undef.xml:4"}));
  }
}

// ---- SubTree -----------------------------------------------------------------------------

TEST_F(LoaderErrors, SubTreeWithUnknownId) {
  const std::string message =
      buildError(mainTree("<Sequence>\n<SubTree ID=\"Nowhere\"/>\n</Sequence>"), "sub.xml");
  EXPECT_TRUE(containsAll(message, {"sub.xml:4", "Nowhere", "Main"}));
}

TEST_F(LoaderErrors, SubTreeWithoutId) {
  const std::string message = buildError(mainTree("<SubTree/>"), "sub.xml");
  EXPECT_TRUE(containsAll(message, {"sub.xml:3", "ID"}));
}

TEST_F(LoaderErrors, TreeThatContainsItselfDirectly) {
  factory_.registerTreesFromText(R"(<root BTCPP_format="4">
<BehaviorTree ID="Loop">
<Sequence>
<AlwaysSuccess/>
<SubTree ID="Loop"/>
</Sequence>
</BehaviorTree>
</root>)",
                                 "self.xml");
  const std::string message = loadErrorOf([&] { Tree tree = factory_.createTree("Loop"); });
  EXPECT_TRUE(containsAll(message, {"self.xml:5", "Loop"}));
}

TEST_F(LoaderErrors, TreeThatContainsItselfThroughAnother) {
  factory_.registerTreesFromText(R"(<root BTCPP_format="4" main_tree_to_execute="A">
<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
<BehaviorTree ID="B">
<Fallback>
<AlwaysFailure/>
<SubTree ID="A"/>
</Fallback>
</BehaviorTree>
</root>)",
                                 "cycle.xml");
  const std::string message = loadErrorOf([&] { Tree tree = factory_.createMainTree(); });
  EXPECT_TRUE(containsAll(message, {"cycle.xml:6", "A", "B"}));
  // Entering the cycle from the other end is rejected too.
  EXPECT_TRUE(
      containsAll(loadErrorOf([&] { Tree tree = factory_.createTree("B"); }), {"cycle.xml:2"}));
}

TEST_F(LoaderErrors, SameSubtreeUsedTwiceIsNotACycle) {
  factory_.registerTreesFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
<BehaviorTree ID="Main">
<Sequence><SubTree ID="Leaf"/><SubTree ID="Middle"/><SubTree ID="Leaf"/></Sequence>
</BehaviorTree>
<BehaviorTree ID="Middle"><SubTree ID="Leaf"/></BehaviorTree>
<BehaviorTree ID="Leaf"><AlwaysSuccess/></BehaviorTree>
</root>)",
                                 "dag.xml");
  Tree tree = factory_.createMainTree();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(tree.subtrees().size(), 5U);
}

TEST_F(LoaderErrors, SubTreeMustNotHaveChildren) {
  const std::string message = buildError(
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n<SubTree ID=\"Leaf\">\n"
      "<AlwaysSuccess/>\n</SubTree>\n</BehaviorTree>\n"
      "<BehaviorTree ID=\"Leaf\"><AlwaysSuccess/></BehaviorTree>\n</root>",
      "kids.xml");
  EXPECT_TRUE(containsAll(message, {"kids.xml:3", "Leaf"}));
}

// ---- tree IDs ----------------------------------------------------------------------------

TEST_F(LoaderErrors, DuplicateTreeIdsInOneFile) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(R"(<root BTCPP_format="4">
<BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree ID="U"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree ID="T"><AlwaysFailure/></BehaviorTree>
</root>)",
                                   "dup.xml");
  });
  EXPECT_TRUE(containsAll(message, {"dup.xml:4", "\"T\"", "dup.xml:2"}));
  EXPECT_TRUE(factory_.registeredTrees().empty()) << "a failed document registers nothing";
}

TEST_F(LoaderErrors, DuplicateTreeIdsAcrossAnInclude) {
  TempDir dir;
  dir.write("other.xml", R"(<root BTCPP_format="4">
<BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree>
</root>)");
  const std::string main = dir.write("main.xml", R"(<root BTCPP_format="4">
<include path="other.xml"/>
<BehaviorTree ID="T"><AlwaysFailure/></BehaviorTree>
</root>)");
  const std::string message = loadErrorOf([&] { factory_.registerTreesFromFile(main); });
  EXPECT_TRUE(containsAll(message, {"main.xml:3", "\"T\"", "other.xml:2"}));
  EXPECT_TRUE(factory_.registeredTrees().empty());
}

TEST_F(LoaderErrors, DuplicateTreeIdsAcrossTwoLoads) {
  factory_.registerTreesFromText(mainTree("<AlwaysSuccess/>"), "first.xml");
  const std::string message = loadErrorOf(
      [&] { factory_.registerTreesFromText(mainTree("<AlwaysFailure/>"), "second.xml"); });
  EXPECT_TRUE(containsAll(message, {"second.xml:2", "Main", "first.xml:2"}));
  // The first definition is still the one registered.
  Tree tree = factory_.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

TEST_F(LoaderErrors, UnnamedTreeNeedsAnIdWhenThereAreSeveral) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(R"(<root BTCPP_format="4">
<BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree><AlwaysSuccess/></BehaviorTree>
</root>)",
                                   "noid.xml");
  });
  EXPECT_TRUE(containsAll(message, {"noid.xml:3", "ID"}));
}

// ---- includes ----------------------------------------------------------------------------

TEST_F(LoaderErrors, MissingIncludeFile) {
  TempDir dir;
  const std::string main = dir.write("main.xml", R"(<root BTCPP_format="4">
<BehaviorTree ID="Main"><AlwaysSuccess/></BehaviorTree>
<include path="nowhere.xml"/>
</root>)");
  const std::string message = loadErrorOf([&] { factory_.registerTreesFromFile(main); });
  EXPECT_TRUE(containsAll(message, {"main.xml:3", "nowhere.xml"}));
  EXPECT_TRUE(factory_.registeredTrees().empty());
}

TEST_F(LoaderErrors, IncludeWithoutPath) {
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText("<root BTCPP_format=\"4\">\n<include/>\n</root>", "inc.xml");
  });
  EXPECT_TRUE(containsAll(message, {"inc.xml:2", "path"}));
}

// Found by fuzzing: the filesystem's own error escaped as std::filesystem::filesystem_error.
TEST_F(LoaderErrors, IncludePathTheSystemRefusesIsALoadError) {
  const std::string too_long_name(300, 'y');  // over NAME_MAX (255)
  const std::string message = loadErrorOf([&] {
    factory_.registerTreesFromText(
        "<root BTCPP_format=\"4\">\n<include path=\"" + too_long_name + ".xml\"/>\n</root>",
        "long.xml");
  });
  EXPECT_TRUE(containsAll(message, {"long.xml:2", "<include path=", "File name too long"}))
      << message;
  EXPECT_TRUE(factory_.registeredTrees().empty());
}

TEST_F(LoaderErrors, IncludesResolveAgainstTheIncludingFilesFolder) {
  TempDir dir;
  // A decoy next to main.xml: resolving "b.xml" against the wrong folder would load it.
  dir.write("b.xml", "<root BTCPP_format=\"4\"><BehaviorTree ID=\"B\"><Broken");
  dir.write("sub/b.xml", R"(<root BTCPP_format="4">
<BehaviorTree ID="B"><AlwaysSuccess/></BehaviorTree>
</root>)");
  dir.write("sub/a.xml", R"(<root BTCPP_format="4">
<include path="b.xml"/>
<BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
</root>)");
  const std::string main =
      dir.write("main.xml", R"(<root BTCPP_format="4" main_tree_to_execute="Main">
<include path="sub/a.xml"/>
<BehaviorTree ID="Main"><SubTree ID="A"/></BehaviorTree>
</root>)");
  factory_.registerTreesFromFile(main);
  EXPECT_EQ(factory_.registeredTrees(), (std::vector<std::string>{"A", "B", "Main"}));
  EXPECT_EQ(factory_.mainTreeId(), "Main");
  Tree tree = factory_.createMainTree();
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

TEST_F(LoaderErrors, AbsoluteIncludePath) {
  TempDir dir;
  const std::string helper = dir.write("lib/helper.xml", R"(<root BTCPP_format="4">
<BehaviorTree ID="Helper"><AlwaysSuccess/></BehaviorTree>
</root>)");
  factory_.registerTreesFromText("<root BTCPP_format=\"4\">\n<include path=\"" + helper +
                                     "\"/>\n<BehaviorTree ID=\"Main\"><SubTree ID=\"Helper\"/>"
                                     "</BehaviorTree>\n</root>",
                                 "abs.xml");
  Tree tree = factory_.createTree("Main");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

TEST_F(LoaderErrors, ErrorsInAnIncludedFileNameThatFile) {
  TempDir dir;
  dir.write("parts/bad.xml", R"(<root BTCPP_format="4">
<BehaviorTree ID="Bad">
<NoSuchNode/>
</BehaviorTree>
</root>)");
  const std::string main = dir.write("main.xml", R"(<root BTCPP_format="4">
<include path="parts/bad.xml"/>
<BehaviorTree ID="Main"><SubTree ID="Bad"/></BehaviorTree>
</root>)");
  factory_.registerTreesFromFile(main);
  const std::string message = loadErrorOf([&] { Tree tree = factory_.createTree("Main"); });
  EXPECT_TRUE(containsAll(message, {"bad.xml:3", "NoSuchNode"}));
  EXPECT_FALSE(contains(message, "main.xml")) << message;
}

TEST_F(LoaderErrors, MalformedIncludedFileNamesThatFile) {
  TempDir dir;
  dir.write("torn.xml", "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n<Sequence>\n</root>");
  const std::string main = dir.write("main.xml", R"(<root BTCPP_format="4">
<include path="torn.xml"/>
</root>)");
  const std::string message = loadErrorOf([&] { factory_.registerTreesFromFile(main); });
  EXPECT_TRUE(containsAll(message, {"torn.xml:"}));
}

TEST_F(LoaderErrors, IncludeCycleIsALoadError) {
  TempDir dir;
  dir.write("a.xml", "<root BTCPP_format=\"4\">\n<include path=\"b.xml\"/>\n</root>");
  dir.write("b.xml", "<root BTCPP_format=\"4\">\n<include path=\"a.xml\"/>\n</root>");
  const std::string message =
      loadErrorOf([&] { factory_.registerTreesFromFile((dir.path() / "a.xml").string()); });
  EXPECT_TRUE(containsAll(message, {"b.xml:2", "a.xml"}));
}

// ---- comments and several trees ----------------------------------------------------------

TEST_F(LoaderErrors, CommentsAreIgnored) {
  factory_.registerTreesFromText(R"(<?xml version="1.0"?>
<!-- a file comment -->
<root BTCPP_format="4">
  <!-- before the tree -->
  <BehaviorTree ID="Main">
    <!-- before the root node -->
    <Inverter>
      <!-- the only child, after a comment -->
      <AlwaysFailure/>
      <!-- <AlwaysSuccess/> commented out, so Inverter still has one child -->
    </Inverter>
  </BehaviorTree>
</root>)",
                                 "comments.xml");
  Tree tree = factory_.createTree("Main");
  EXPECT_EQ(tree.nodeCount(), 2U);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
}

TEST_F(LoaderErrors, LineNumbersCountCommentLines) {
  const std::string message = buildError(R"(<root BTCPP_format="4">
<!--
  three
  lines
-->
<BehaviorTree ID="Main"><Bogus/></BehaviorTree>
</root>)",
                                         "lines.xml");
  EXPECT_TRUE(containsAll(message, {"lines.xml:6", "Bogus"}));
}

TEST_F(LoaderErrors, SeveralTreesWithMainTreeToExecute) {
  factory_.registerTreesFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Second">
<BehaviorTree ID="First"><AlwaysFailure/></BehaviorTree>
<BehaviorTree ID="Second"><AlwaysSuccess/></BehaviorTree>
<BehaviorTree ID="Third"><AlwaysFailure/></BehaviorTree>
</root>)",
                                 "many.xml");
  EXPECT_EQ(factory_.registeredTrees(), (std::vector<std::string>{"First", "Second", "Third"}));
  EXPECT_EQ(factory_.mainTreeId(), "Second");
  Tree main = factory_.createMainTree();
  EXPECT_EQ(main.tickOnce(), NodeStatus::kSuccess);
  Tree first = factory_.createTree("First");
  EXPECT_EQ(first.tickOnce(), NodeStatus::kFailure);
}

TEST_F(LoaderErrors, MainTreeToExecuteNamingNoTree) {
  factory_.registerTreesFromText(R"(<root BTCPP_format="4" main_tree_to_execute="Absent">
<BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
</root>)",
                                 "main.xml");
  const std::string message = loadErrorOf([&] { (void)factory_.mainTreeId(); });
  EXPECT_TRUE(containsAll(message, {"main.xml", "Absent"}));
}

TEST_F(LoaderErrors, UnknownTreeIdForCreateTree) {
  factory_.registerTreesFromText(mainTree("<AlwaysSuccess/>"), "one.xml");
  const std::string message = loadErrorOf([&] { Tree tree = factory_.createTree("Other"); });
  EXPECT_TRUE(containsAll(message, {"Other", "Main"}));
}

}  // namespace
}  // namespace tactex::bt
