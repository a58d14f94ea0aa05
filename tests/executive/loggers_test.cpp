// Loggers (console, JSON lines, SQLite), tick counts and the Groot2 node model.
#include "tactex/executive/loggers.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <tinyxml2.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/sqlite_logger.hpp"

namespace tactex::bt {
namespace {

constexpr const char* kSequenceXml = R"(<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence><AlwaysSuccess/><AlwaysFailure/></Sequence>
  </BehaviorTree>
</root>)";

constexpr const char* kSubtreeXml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><SubTree ID="Inner"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Inner">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>)";

// ---- helpers ----------------------------------------------------------------------------------

// A file under the test temp dir, removed before and after the test.
class TempFile {
 public:
  explicit TempFile(const std::string& name) : path_(::testing::TempDir() + "tactex_" + name) {
    std::remove(path_.c_str());
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// The node with this registration ID (the first one, in tree order).
const TreeNode* findNode(const Tree& tree, const std::string& id) {
  const TreeNode* found = nullptr;
  tree.visitNodes([&](TreeNode& node) {
    if (found == nullptr && node.registrationId() == id) found = &node;
  });
  return found;
}

struct Expected {
  const char* id;  // registration ID of the node
  const char* from;
  const char* to;
};

// Sequence(AlwaysSuccess, AlwaysFailure) ticked once: the sequence starts, its children
// complete, it resets them and fails, and the tree puts the root back to IDLE.
const std::vector<Expected> kSequenceTransitions = {
    {"Sequence", "IDLE", "RUNNING"},      {"AlwaysSuccess", "IDLE", "SUCCESS"},
    {"AlwaysFailure", "IDLE", "FAILURE"}, {"AlwaysSuccess", "SUCCESS", "IDLE"},
    {"AlwaysFailure", "FAILURE", "IDLE"}, {"Sequence", "RUNNING", "FAILURE"},
    {"Sequence", "FAILURE", "IDLE"},
};

// Appends code point cp (BMP only: that is all the loggers escape to) as UTF-8.
void appendUtf8(std::string& out, unsigned cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// A strict reader for the flat objects the JSON logger writes: string and integer values only.
class FlatJsonReader {
 public:
  explicit FlatJsonReader(std::string_view text) : text_(text) {}

  // The decoded fields, or nullopt when the text is not exactly one valid flat object.
  std::optional<std::map<std::string, std::string>> read() {
    std::map<std::string, std::string> fields;
    if (!consume('{')) return std::nullopt;
    do {
      auto key = readString();
      if (!key || !consume(':')) return std::nullopt;
      auto value = peek() == '"' ? readString() : readInteger();
      if (!value || fields.count(*key) != 0) return std::nullopt;
      fields[*key] = *value;
    } while (consume(','));
    if (!consume('}') || pos_ != text_.size()) return std::nullopt;
    return fields;
  }

 private:
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  bool consume(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }

  std::optional<std::string> readInteger() {
    const std::size_t begin = pos_;
    consume('-');
    while (peek() >= '0' && peek() <= '9')
      ++pos_;
    if (pos_ == begin || text_[pos_ - 1] == '-') return std::nullopt;
    return std::string(text_.substr(begin, pos_ - begin));
  }

  std::optional<std::string> readString() {
    if (!consume('"')) return std::nullopt;
    std::string out;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) return std::nullopt;  // must be escaped
      if (c != '\\') {
        out += c;
      } else if (!readEscape(out)) {
        return std::nullopt;
      }
    }
    return std::nullopt;
  }

  bool readEscape(std::string& out) {
    const char c = pos_ < text_.size() ? text_[pos_++] : '\0';
    const std::map<char, char> simple = {{'"', '"'},  {'\\', '\\'}, {'/', '/'},  {'b', '\b'},
                                         {'f', '\f'}, {'n', '\n'},  {'r', '\r'}, {'t', '\t'}};
    if (auto it = simple.find(c); it != simple.end()) {
      out += it->second;
      return true;
    }
    if (c != 'u' || pos_ + 4 > text_.size()) return false;
    unsigned cp = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = text_[pos_++];
      cp <<= 4;
      if (h >= '0' && h <= '9') {
        cp |= static_cast<unsigned>(h - '0');
      } else if (h >= 'a' && h <= 'f') {
        cp |= static_cast<unsigned>(h - 'a' + 10);
      } else if (h >= 'A' && h <= 'F') {
        cp |= static_cast<unsigned>(h - 'A' + 10);
      } else {
        return false;
      }
    }
    appendUtf8(out, cp);
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::optional<std::map<std::string, std::string>> parseJsonLine(const std::string& line) {
  return FlatJsonReader(line).read();
}

// A connection to a log file, with string results; read-only unless asked.
class Database {
 public:
  explicit Database(const std::string& path, bool writable = false) {
    const int flags = writable ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << "cannot open " << path << ": " << sqlite3_errmsg(db_);
    }
  }
  ~Database() { sqlite3_close(db_); }
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Every row of the query; NULL reads as "<null>". A failing query fails the test.
  std::vector<std::vector<std::string>> query(const std::string& sql) {
    std::vector<std::vector<std::string>> rows;
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db_);
      return rows;
    }
    while (sqlite3_step(statement) == SQLITE_ROW)
      rows.push_back(readRow(statement));
    sqlite3_finalize(statement);
    return rows;
  }

  std::string scalar(const std::string& sql) {
    const auto rows = query(sql);
    if (rows.size() != 1 || rows[0].size() != 1) return "<not one value>";
    return rows[0][0];
  }

 private:
  static std::vector<std::string> readRow(sqlite3_stmt* statement) {
    std::vector<std::string> row;
    for (int i = 0; i < sqlite3_column_count(statement); ++i) {
      const unsigned char* text = sqlite3_column_text(statement, i);
      const int size = sqlite3_column_bytes(statement, i);
      row.push_back(text == nullptr ? std::string("<null>")
                                    : std::string(reinterpret_cast<const char*>(text),
                                                  static_cast<std::size_t>(size)));
    }
    return row;
  }

  sqlite3* db_ = nullptr;
};

std::string errorMessage(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no Error thrown>";
}

class LoggerTest : public ::testing::Test {
 protected:
  Tree sequenceTree() { return factory_.createTreeFromText(kSequenceXml); }
  Factory factory_;
};

// ---- ConsoleLogger ----------------------------------------------------------------------------

TEST_F(LoggerTest, ConsolePrintsEveryTransitionInOrder) {
  Tree tree = sequenceTree();
  std::ostringstream out;
  {
    ConsoleLogger logger(tree, out);
    EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
  }
  const auto lines = splitLines(out.str());
  ASSERT_EQ(lines.size(), kSequenceTransitions.size()) << out.str();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Expected& e = kSequenceTransitions[i];
    const TreeNode* node = findNode(tree, e.id);
    ASSERT_NE(node, nullptr) << e.id;
    const std::string tail = "  " + node->path() + "  " + e.from + " -> " + e.to;
    ASSERT_GT(lines[i].size(), tail.size()) << lines[i];
    EXPECT_EQ(lines[i].substr(lines[i].size() - tail.size()), tail) << "line " << i;
    // The line starts with the time in milliseconds: "   0.012 ms".
    EXPECT_NE(lines[i].find(" ms  "), std::string::npos) << lines[i];
    EXPECT_NO_THROW(std::stod(lines[i])) << lines[i];
  }
}

TEST_F(LoggerTest, ConsoleStopsWhenDestroyed) {
  Tree tree = sequenceTree();
  std::ostringstream out;
  { ConsoleLogger logger(tree, out); }
  tree.tickOnce();
  EXPECT_EQ(out.str(), "");
  EXPECT_FALSE(tree.context().hasObservers());
}

// ---- JsonLinesLogger --------------------------------------------------------------------------

TEST_F(LoggerTest, JsonLinesHoldOneObjectPerTransition) {
  TempFile file("transitions.jsonl");
  Tree tree = sequenceTree();
  {
    JsonLinesLogger logger(tree, file.path());
    tree.tickOnce();
  }
  const auto lines = readLines(file.path());
  ASSERT_EQ(lines.size(), kSequenceTransitions.size());
  long long last_t_us = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto fields = parseJsonLine(lines[i]);
    ASSERT_TRUE(fields.has_value()) << "not a flat JSON object: " << lines[i];
    const Expected& e = kSequenceTransitions[i];
    const TreeNode* node = findNode(tree, e.id);
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(fields->size(), 7U) << lines[i];
    EXPECT_EQ(fields->at("from"), e.from) << lines[i];
    EXPECT_EQ(fields->at("to"), e.to) << lines[i];
    EXPECT_EQ(fields->at("id"), e.id) << lines[i];
    EXPECT_EQ(fields->at("node"), node->path()) << lines[i];
    EXPECT_EQ(fields->at("uid"), std::to_string(node->uid())) << lines[i];
    EXPECT_EQ(fields->at("tree"), "Main") << lines[i];
    const long long t_us = std::stoll(fields->at("t_us"));
    EXPECT_GE(t_us, last_t_us) << "time goes backwards at line " << i;
    last_t_us = t_us;
  }
}

TEST_F(LoggerTest, JsonLinesEscapeNames) {
  // A quote, a backslash, a tab, a newline, valid UTF-8 and a byte that is not UTF-8.
  const std::string odd_name = "say \"hi\"\\now\tand\nthen gr\xC3\xBC\xC3\x9F \xFF!";
  const std::string xml = std::string(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">)") +
                          R"(<AlwaysSuccess name="say &quot;hi&quot;\now&#9;and&#10;then )" +
                          "gr\xC3\xBC\xC3\x9F \xFF!\"/></BehaviorTree></root>";
  Tree tree = factory_.createTreeFromText(xml);
  ASSERT_EQ(tree.rootNode()->name(), odd_name);
  TempFile file("escaped.jsonl");
  {
    JsonLinesLogger logger(tree, file.path());
    tree.tickOnce();
  }
  const auto lines = readLines(file.path());
  ASSERT_EQ(lines.size(), 2U);  // IDLE -> SUCCESS -> IDLE: the newline did not split a line
  const auto fields = parseJsonLine(lines[0]);
  ASSERT_TRUE(fields.has_value()) << lines[0];
  std::string expected_path = tree.rootNode()->path();
  expected_path.replace(expected_path.find('\xFF'), 1, "\xEF\xBF\xBD");  // U+FFFD
  EXPECT_EQ(fields->at("node"), expected_path);
  EXPECT_NE(lines[0].find("\\\"hi\\\"\\\\now\\tand\\nthen gr\xC3\xBC\xC3\x9F \\ufffd!"),
            std::string::npos)
      << lines[0];
}

TEST_F(LoggerTest, JsonLinesFlushWritesWhatWasLogged) {
  TempFile file("flushed.jsonl");
  Tree tree = sequenceTree();
  JsonLinesLogger logger(tree, file.path());
  tree.tickOnce();
  logger.flush();
  EXPECT_EQ(readLines(file.path()).size(), kSequenceTransitions.size());
}

TEST_F(LoggerTest, JsonLinesUnwritablePathNamesIt) {
  Tree tree = sequenceTree();
  const std::string path = "/nonexistent-tactex-dir/log.jsonl";
  const std::string message = errorMessage([&] { JsonLinesLogger logger(tree, path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_FALSE(tree.context().hasObservers());
}

// ---- tickCounts -------------------------------------------------------------------------------

TEST_F(LoggerTest, TickCountsCountEveryTickPerNode) {
  Tree tree = factory_.createTreeFromText(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
      <Sequence>
        <Fallback><AlwaysSuccess/><AlwaysFailure/></Fallback>
        <AlwaysSuccess/>
      </Sequence></BehaviorTree></root>)");
  tree.tickOnce();
  tree.tickOnce();
  const auto counts = tickCounts(tree);
  ASSERT_EQ(counts.size(), tree.nodeCount());
  ASSERT_EQ(counts.size(), 5U);
  std::vector<std::string> paths;
  tree.visitNodes([&](TreeNode& node) { paths.push_back(node.path()); });
  const std::vector<std::uint64_t> expected = {2, 2, 2, 0, 2};  // the Fallback stops at SUCCESS
  for (std::size_t i = 0; i < counts.size(); ++i) {
    EXPECT_EQ(counts[i].path, paths[i]);
    EXPECT_EQ(counts[i].ticks, expected[i]) << counts[i].path;
  }
}

// ---- SqliteLogger -----------------------------------------------------------------------------

TEST_F(LoggerTest, SqliteRecordsRunAndTransitions) {
  TempFile file("run.db");
  Tree tree = sequenceTree();
  std::int64_t run_id = 0;
  {
    SqliteLogger logger(tree, file.path());
    run_id = logger.runId();
    tree.tickOnce();
  }
  EXPECT_EQ(run_id, 1);
  Database db(file.path());
  const auto runs = db.query("SELECT run_id, main_tree, started_utc, xml FROM runs");
  ASSERT_EQ(runs.size(), 1U);
  EXPECT_EQ(runs[0][0], "1");
  EXPECT_EQ(runs[0][1], "Main");
  EXPECT_EQ(runs[0][3], tree.sourceXml());
  const std::string& started = runs[0][2];  // 2024-05-01T12:34:56.789Z
  ASSERT_EQ(started.size(), 24U) << started;
  EXPECT_EQ(started[10], 'T');
  EXPECT_EQ(started.back(), 'Z');

  const auto rows = db.query(
      "SELECT run_id, node_uid, node_path, node_type, tree, previous, current, t_us "
      "FROM transitions ORDER BY rowid");
  ASSERT_EQ(rows.size(), kSequenceTransitions.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Expected& e = kSequenceTransitions[i];
    const TreeNode* node = findNode(tree, e.id);
    ASSERT_NE(node, nullptr);
    EXPECT_EQ(rows[i][0], "1");
    EXPECT_EQ(rows[i][1], std::to_string(node->uid()));
    EXPECT_EQ(rows[i][2], node->path());
    EXPECT_EQ(rows[i][3], e.id);
    EXPECT_EQ(rows[i][4], "Main");
    EXPECT_EQ(rows[i][5], e.from) << "row " << i;
    EXPECT_EQ(rows[i][6], e.to) << "row " << i;
    EXPECT_GE(std::stoll(rows[i][7]), 0);
  }
}

TEST_F(LoggerTest, SqliteBuffersUntilFlush) {
  TempFile file("buffered.db");
  Tree tree = sequenceTree();
  SqliteLogger logger(tree, file.path());
  tree.tickOnce();
  Database db(file.path());
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), "0");
  logger.flush();
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), "7");
  logger.flush();  // nothing new: nothing written twice
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), "7");
}

TEST_F(LoggerTest, SqliteFlushesByItselfWhenTheBufferFills) {
  TempFile file("autoflush.db");
  Tree tree = sequenceTree();
  SqliteLogger logger(tree, file.path());
  const TreeNode* root = tree.rootNode();
  for (int i = 0; i < 5000; ++i) {
    tree.context().notify(
        {std::chrono::steady_clock::now(), root, NodeStatus::kIdle, NodeStatus::kRunning});
  }
  Database db(file.path());
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), "4096");
  logger.flush();
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), "5000");
}

TEST_F(LoggerTest, SqliteSubtreeNodesNameTheirTree) {
  TempFile file("subtree.db");
  Tree tree = factory_.createTreeFromText(kSubtreeXml);
  {
    SqliteLogger logger(tree, file.path());
    EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  }
  Database db(file.path());
  const auto rows =
      db.query("SELECT DISTINCT node_type, tree, node_path FROM transitions ORDER BY node_uid");
  ASSERT_EQ(rows.size(), 3U);
  // The SubTree node belongs to the tree that uses it; the subtree's body to the subtree.
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"Sequence", "Main", findNode(tree, "Sequence")->path()}));
  EXPECT_EQ(rows[1],
            (std::vector<std::string>{"SubTree", "Main", findNode(tree, "SubTree")->path()}));
  EXPECT_EQ(rows[2], (std::vector<std::string>{"AlwaysSuccess", "Inner",
                                               findNode(tree, "AlwaysSuccess")->path()}));
  EXPECT_EQ(db.scalar("SELECT main_tree FROM runs"), "Main");
}

TEST_F(LoggerTest, SqliteLoggersSharingAFileGetTheirOwnRuns) {
  TempFile file("shared.db");
  Tree tree = sequenceTree();
  {
    SqliteLogger first(tree, file.path());
    SqliteLogger second(tree, file.path());
    EXPECT_EQ(first.runId(), 1);
    EXPECT_EQ(second.runId(), 2);
    tree.tickOnce();
  }
  {
    SqliteLogger third(tree, file.path());  // a later run appends to the same file
    EXPECT_EQ(third.runId(), 3);
  }
  Database db(file.path());
  const auto rows = db.query("SELECT run_id, COUNT(*) FROM transitions GROUP BY run_id");
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"1", "7"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"2", "7"}));
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM runs"), "3");
}

TEST_F(LoggerTest, SqliteAndJsonRecordTransitionsFromSeveralThreads) {
  TempFile db_file("threads.db");
  TempFile json_file("threads.jsonl");
  Tree tree = sequenceTree();
  constexpr int kThreads = 4;
  constexpr int kPerThread = 3000;  // crosses the automatic flush threshold
  {
    SqliteLogger sqlite(tree, db_file.path());
    JsonLinesLogger json(tree, json_file.path());
    std::vector<std::thread> threads;
    threads.reserve(kThreads);
    std::vector<const TreeNode*> nodes;
    tree.visitNodes([&](TreeNode& node) { nodes.push_back(&node); });
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&tree, node = nodes[static_cast<std::size_t>(t) % nodes.size()]] {
        for (int i = 0; i < kPerThread; ++i) {
          tree.context().notify(
              {std::chrono::steady_clock::now(), node, NodeStatus::kRunning, NodeStatus::kSuccess});
        }
      });
    }
    for (auto& thread : threads)
      thread.join();
  }
  Database db(db_file.path());
  EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM transitions"), std::to_string(kThreads * kPerThread));
  const auto lines = readLines(json_file.path());
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kThreads * kPerThread));
  for (const auto& line : lines) {
    const auto fields = parseJsonLine(line);
    ASSERT_TRUE(fields.has_value()) << line;
    ASSERT_EQ(fields->at("to"), "SUCCESS");
  }
}

TEST_F(LoggerTest, SqliteWriteErrorsReachFlush) {
  TempFile file("write_error.db");
  Tree tree = sequenceTree();
  SqliteLogger logger(tree, file.path());
  Database(file.path(), true).query("DROP TABLE transitions");  // another process breaks it
  tree.tickOnce();
  const std::string message = errorMessage([&] { logger.flush(); });
  EXPECT_NE(message.find(file.path()), std::string::npos) << message;
  EXPECT_NE(message.find("no such table"), std::string::npos) << message;  // sqlite's words
}

TEST_F(LoggerTest, SqliteAutomaticFlushErrorsReachTheNextFlush) {
  TempFile file("auto_error.db");
  Tree tree = sequenceTree();
  SqliteLogger logger(tree, file.path());
  Database(file.path(), true).query("DROP TABLE transitions");
  for (int i = 0; i < 4096; ++i) {  // the automatic flush fails inside the observer...
    tree.context().notify({std::chrono::steady_clock::now(), tree.rootNode(), NodeStatus::kIdle,
                           NodeStatus::kRunning});
  }
  // ...without throwing into the tick, and the next flush reports it.
  const std::string message = errorMessage([&] { logger.flush(); });
  EXPECT_NE(message.find("no such table"), std::string::npos) << message;
  EXPECT_EQ(errorMessage([&] { logger.flush(); }), "<no Error thrown>");  // reported once
}

TEST_F(LoggerTest, SqliteUnopenablePathNamesIt) {
  Tree tree = sequenceTree();
  const std::string path = "/nonexistent-tactex-dir/run.db";
  const std::string message = errorMessage([&] { SqliteLogger logger(tree, path); });
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("unable to open"), std::string::npos) << message;  // sqlite's words
  EXPECT_FALSE(tree.context().hasObservers());
}

TEST_F(LoggerTest, SqliteFileThatIsNotADatabaseIsAnError) {
  TempFile file("garbage.db");
  std::ofstream(file.path()) << "this is a text file, long enough to have a header page......"
                             << std::string(200, 'x');
  Tree tree = sequenceTree();
  const std::string message = errorMessage([&] { SqliteLogger logger(tree, file.path()); });
  EXPECT_NE(message.find(file.path()), std::string::npos) << message;
  EXPECT_NE(message.find("not a database"), std::string::npos) << message;
}

// ---- TreeNodesModel ---------------------------------------------------------------------------

class ModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const SimpleTick succeed = [](TreeNode&) { return NodeStatus::kSuccess; };
    factory_.registerSimpleAction("Grip", succeed, {InputPort<double>("force", "2.5", "newtons")});
    factory_.registerSimpleCondition(
        "IsHolding", succeed,
        {OutputPort<std::string>("object", "what is held"), BidirectionalPort("counter")});
  }

  // Parses the model and returns the <TreeNodesModel> element, failing the test if it is not
  // well formed.
  const tinyxml2::XMLElement* parseModel(const std::string& xml) {
    if (doc_.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS) {
      ADD_FAILURE() << "not well-formed XML: " << doc_.ErrorStr() << "\n" << xml;
      return nullptr;
    }
    const tinyxml2::XMLElement* root = doc_.RootElement();
    EXPECT_STREQ(root->Name(), "root");
    EXPECT_STREQ(root->Attribute("BTCPP_format"), "4");
    return root->FirstChildElement("TreeNodesModel");
  }

  static const tinyxml2::XMLElement* findModel(const tinyxml2::XMLElement* model,
                                               const std::string& id) {
    for (auto* e = model->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      if (e->Attribute("ID", id.c_str()) != nullptr) return e;
    }
    return nullptr;
  }

  static int countChildren(const tinyxml2::XMLElement* element) {
    int n = 0;
    for (auto* e = element->FirstChildElement(); e != nullptr; e = e->NextSiblingElement())
      ++n;
    return n;
  }

  Factory factory_;
  tinyxml2::XMLDocument doc_;
};

TEST_F(ModelTest, ListsCustomNodesWithTheirPorts) {
  const tinyxml2::XMLElement* model = parseModel(factory_.treeNodesModelXml());
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(countChildren(model), 2);  // the built-ins are left out

  const tinyxml2::XMLElement* grip = findModel(model, "Grip");
  ASSERT_NE(grip, nullptr);
  EXPECT_STREQ(grip->Name(), "Action");
  const tinyxml2::XMLElement* force = grip->FirstChildElement();
  ASSERT_NE(force, nullptr);
  EXPECT_STREQ(force->Name(), "input_port");
  EXPECT_STREQ(force->Attribute("name"), "force");
  EXPECT_STREQ(force->Attribute("type"), "double");
  EXPECT_STREQ(force->Attribute("default"), "2.5");
  EXPECT_STREQ(force->GetText(), "newtons");
  EXPECT_EQ(force->NextSiblingElement(), nullptr);

  const tinyxml2::XMLElement* holding = findModel(model, "IsHolding");
  ASSERT_NE(holding, nullptr);
  EXPECT_STREQ(holding->Name(), "Condition");
  const tinyxml2::XMLElement* object = holding->FirstChildElement("output_port");
  ASSERT_NE(object, nullptr);
  EXPECT_STREQ(object->Attribute("name"), "object");
  EXPECT_STREQ(object->Attribute("type"), "std::string");
  EXPECT_EQ(object->Attribute("default"), nullptr);
  EXPECT_STREQ(object->GetText(), "what is held");
  const tinyxml2::XMLElement* counter = holding->FirstChildElement("inout_port");
  ASSERT_NE(counter, nullptr);
  EXPECT_STREQ(counter->Attribute("name"), "counter");
  EXPECT_EQ(counter->Attribute("type"), nullptr);  // untyped
  EXPECT_EQ(counter->GetText(), nullptr);
}

TEST_F(ModelTest, IncludesBuiltinsOnlyWhenAsked) {
  EXPECT_EQ(factory_.treeNodesModelXml().find("\"Sequence\""), std::string::npos);
  const tinyxml2::XMLElement* model = parseModel(factory_.treeNodesModelXml(true));
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(countChildren(model), static_cast<int>(factory_.manifests().size()));
  const std::map<std::string, std::string> tags = {
      {"Sequence", "Control"}, {"Inverter", "Decorator"},        {"AlwaysSuccess", "Action"},
      {"SubTree", "SubTree"},  {"ScriptCondition", "Condition"}, {"Grip", "Action"}};
  for (const auto& [id, tag] : tags) {
    const tinyxml2::XMLElement* node = findModel(model, id);
    ASSERT_NE(node, nullptr) << id;
    EXPECT_EQ(std::string(node->Name()), tag) << id;
  }
}

TEST_F(ModelTest, EscapesMarkupInNamesDefaultsAndDescriptions) {
  factory_.registerSimpleAction(
      "Say<&>", [](TreeNode&) { return NodeStatus::kSuccess; },
      {InputPort<std::string>("text", "a<b & \"c\" 'd'", "says <things> & more")});
  const std::string xml = factory_.treeNodesModelXml();
  const tinyxml2::XMLElement* model = parseModel(xml);
  ASSERT_NE(model, nullptr);
  const tinyxml2::XMLElement* say = findModel(model, "Say<&>");
  ASSERT_NE(say, nullptr) << xml;
  const tinyxml2::XMLElement* text = say->FirstChildElement("input_port");
  ASSERT_NE(text, nullptr);
  EXPECT_STREQ(text->Attribute("default"), "a<b & \"c\" 'd'");
  EXPECT_STREQ(text->GetText(), "says <things> & more");
}

}  // namespace
}  // namespace tactex::bt
