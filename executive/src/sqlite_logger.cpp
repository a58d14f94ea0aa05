#include "tactex/executive/sqlite_logger.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <string_view>
#include <vector>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/loggers.hpp"

namespace tactex::bt {
namespace {

// Big enough that a transaction amortizes its fsync, small enough that a flush from the
// ticking thread stays short.
constexpr std::size_t kAutoFlushRows = 4096;
// Another process may be writing the same file: wait for its transaction instead of failing.
constexpr int kBusyTimeoutMs = 5000;

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS runs(run_id INTEGER PRIMARY KEY, main_tree TEXT,"
    " started_utc TEXT, xml TEXT);"
    "CREATE TABLE IF NOT EXISTS transitions(run_id INTEGER, t_us INTEGER, node_uid INTEGER,"
    " node_path TEXT, node_type TEXT, tree TEXT, previous TEXT, current TEXT);";

struct DatabaseCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StatementFinalizer {
  void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
};
using Database = std::unique_ptr<sqlite3, DatabaseCloser>;
using Statement = std::unique_ptr<sqlite3_stmt, StatementFinalizer>;

// A buffered transition. Nodes are kept as pointers (the tree outlives the logger), so that
// recording on the ticking thread copies no strings.
struct Row {
  std::int64_t t_us;
  const TreeNode* node;
  NodeStatus previous;
  NodeStatus current;
};

// "2024-05-01T12:34:56.789Z"
std::string utcNow() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[40];
  const std::size_t length = std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + length, sizeof(text) - length, ".%03dZ", static_cast<int>(ms));
  return text;
}

}  // namespace

struct SqliteLogger::Impl {
  Impl(const Tree& tree_in, const std::string& path_in);

  void record(const Transition& transition);
  void flush();

  [[noreturn]] void fail(const std::string& what) const;
  void exec(const char* sql, const char* what);
  Statement prepare(const char* sql);
  void bindText(sqlite3_stmt* statement, int index, std::string_view text);
  void insertRun();
  void writeRows(const std::vector<Row>& rows);
  void insertRow(const Row& row);
  void flushFromObserver() noexcept;

  const Tree& tree;
  std::string path;
  Database db;
  Statement insert_transition;  // declared after db: finalized before the database closes
  std::int64_t run_id = 0;
  std::chrono::steady_clock::time_point start;
  int observer_id = -1;

  std::mutex buffer_mutex;  // guards buffer; held only to append or swap
  std::vector<Row> buffer;
  std::mutex db_mutex;         // serializes writes; guards deferred_error
  std::string deferred_error;  // an automatic flush failed: the next flush() reports it
};

SqliteLogger::Impl::Impl(const Tree& tree_in, const std::string& path_in)
    : tree(tree_in), path(path_in), start(std::chrono::steady_clock::now()) {
  sqlite3* raw = nullptr;
  const int rc =
      sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  db.reset(raw);  // sqlite hands out a handle even on failure; it must be closed
  if (rc != SQLITE_OK) {
    throw Error("SQLite log '" + path +
                "': cannot open: " + (raw != nullptr ? sqlite3_errmsg(raw) : sqlite3_errstr(rc)));
  }
  sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
  exec(kSchema, "cannot create the tables");
  insertRun();
  insert_transition = prepare(
      "INSERT INTO transitions(run_id, t_us, node_uid, node_path, node_type, tree, previous,"
      " current) VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
  buffer.reserve(kAutoFlushRows);
}

void SqliteLogger::Impl::fail(const std::string& what) const {
  throw Error("SQLite log '" + path + "': " + what + ": " + sqlite3_errmsg(db.get()));
}

void SqliteLogger::Impl::exec(const char* sql, const char* what) {
  if (sqlite3_exec(db.get(), sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(what);
}

Statement SqliteLogger::Impl::prepare(const char* sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db.get(), sql, -1, &raw, nullptr) != SQLITE_OK) {
    fail(std::string("cannot prepare '") + sql + "'");
  }
  return Statement(raw);
}

// The text must stay alive until the statement is stepped (nullptr = SQLITE_STATIC, spelled
// without the macro's C-style cast).
void SqliteLogger::Impl::bindText(sqlite3_stmt* statement, int index, std::string_view text) {
  if (sqlite3_bind_text(statement, index, text.data(), static_cast<int>(text.size()), nullptr) !=
      SQLITE_OK) {
    fail("cannot bind a value");
  }
}

void SqliteLogger::Impl::insertRun() {
  Statement insert = prepare("INSERT INTO runs(main_tree, started_utc, xml) VALUES(?, ?, ?)");
  const std::string started = utcNow();
  static const std::string kNoTree;
  bindText(insert.get(), 1, tree.subtrees().empty() ? kNoTree : tree.subtrees().front().tree_id);
  bindText(insert.get(), 2, started);
  bindText(insert.get(), 3, tree.sourceXml());
  if (sqlite3_step(insert.get()) != SQLITE_DONE) fail("cannot record the run");
  run_id = sqlite3_last_insert_rowid(db.get());
}

void SqliteLogger::Impl::insertRow(const Row& row) {
  sqlite3_stmt* statement = insert_transition.get();
  const TreeNode& node = *row.node;
  sqlite3_bind_int64(statement, 1, run_id);
  sqlite3_bind_int64(statement, 2, row.t_us);
  sqlite3_bind_int64(statement, 3, node.uid());
  bindText(statement, 4, node.path());
  bindText(statement, 5, node.registrationId());
  bindText(statement, 6, treeIdOf(tree, node));
  bindText(statement, 7, toString(row.previous));
  bindText(statement, 8, toString(row.current));
  const int rc = sqlite3_step(statement);
  sqlite3_reset(statement);
  if (rc != SQLITE_DONE) fail("cannot write a transition");
}

void SqliteLogger::Impl::writeRows(const std::vector<Row>& rows) {
  exec("BEGIN", "cannot begin a transaction");
  try {
    for (const Row& row : rows)
      insertRow(row);
    exec("COMMIT", "cannot commit the transitions");
  } catch (...) {
    // Leave the file as it was before this flush; the rows are lost and the error says so.
    sqlite3_exec(db.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void SqliteLogger::Impl::record(const Transition& transition) {
  const auto t_us =
      std::chrono::duration_cast<std::chrono::microseconds>(transition.time - start).count();
  bool full = false;
  {
    std::lock_guard<std::mutex> lock(buffer_mutex);
    buffer.push_back({t_us, transition.node, transition.previous, transition.current});
    full = buffer.size() >= kAutoFlushRows;
  }
  if (full) flushFromObserver();
}

void SqliteLogger::Impl::flush() {
  std::lock_guard<std::mutex> write_lock(db_mutex);
  std::vector<Row> rows;
  {
    std::lock_guard<std::mutex> lock(buffer_mutex);
    rows.swap(buffer);
    buffer.reserve(kAutoFlushRows);
  }
  if (!rows.empty()) writeRows(rows);
  if (!deferred_error.empty()) {
    const std::string message = std::move(deferred_error);
    deferred_error.clear();
    throw Error(message);
  }
}

// An exception must not escape into the node that changed its status: keep it for flush().
void SqliteLogger::Impl::flushFromObserver() noexcept {
  try {
    flush();
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(db_mutex);
    if (deferred_error.empty()) deferred_error = e.what();
  }
}

SqliteLogger::SqliteLogger(const Tree& tree, const std::string& path)
    : impl_(std::make_unique<Impl>(tree, path)) {
  Impl* impl = impl_.get();
  impl->observer_id = tree.context().addObserver(
      [impl](const Transition& transition) { impl->record(transition); });
}

SqliteLogger::~SqliteLogger() {
  impl_->tree.context().removeObserver(impl_->observer_id);
  try {
    impl_->flush();
  } catch (const std::exception&) {
    // A destructor cannot report it; call flush() first to see write errors.
  }
}

void SqliteLogger::flush() {
  impl_->flush();
}

std::int64_t SqliteLogger::runId() const {
  return impl_->run_id;
}

}  // namespace tactex::bt
