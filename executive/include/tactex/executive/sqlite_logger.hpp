// Records a tree run in an SQLite file: the tree's XML once, then every status transition.
//
//   runs(run_id INTEGER PRIMARY KEY, main_tree TEXT, started_utc TEXT, xml TEXT)
//   transitions(run_id INTEGER, t_us INTEGER, node_uid INTEGER, node_path TEXT,
//               node_type TEXT, tree TEXT, previous TEXT, current TEXT)
//
// Transitions are buffered and written in transactions, so logging does not slow ticking: on
// flush(), on destruction, and by themselves every 4096 transitions. t_us counts from when the
// logger was attached; previous/current are "IDLE", "RUNNING", ...; tree is the ID of the
// <BehaviorTree> the node belongs to. The tree must outlive the logger.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tactex/executive/tree.hpp"

namespace tactex::bt {

class SqliteLogger {
 public:
  // Opens (or creates) the file; several runs may share one file. Throws Error naming the
  // path when SQLite cannot open or write it.
  SqliteLogger(const Tree& tree, const std::string& path);
  ~SqliteLogger();  // flushes
  SqliteLogger(const SqliteLogger&) = delete;
  SqliteLogger& operator=(const SqliteLogger&) = delete;

  // Writes the buffered transitions in one transaction. Throws Error naming the path if that
  // fails, or if an earlier automatic flush failed (its transitions are lost).
  void flush();
  [[nodiscard]] std::int64_t runId() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::bt
