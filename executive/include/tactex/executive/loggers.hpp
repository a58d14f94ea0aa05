// Observers that record every status transition of a tree: on a console, as JSON lines, or
// in SQLite (sqlite_logger.hpp). Attach one for as long as it lives; it detaches itself. The
// tree must outlive its loggers and stay where it is (a moved-from Tree has no context). Nodes
// report from the thread that changed their status, so every logger is thread-safe.
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "tactex/executive/tree.hpp"

namespace tactex::bt {

// Prints "  12.345 ms  Main/Sequence::1  IDLE -> RUNNING" for every transition (time since the
// logger was attached).
class ConsoleLogger {
 public:
  explicit ConsoleLogger(const Tree& tree, std::ostream& out);
  ~ConsoleLogger();
  ConsoleLogger(const ConsoleLogger&) = delete;
  ConsoleLogger& operator=(const ConsoleLogger&) = delete;

 private:
  const Tree& tree_;
  int observer_id_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;  // threaded actions report from their own threads
};

// One JSON object per line and transition:
// {"t_us":1234,"uid":3,"node":"Main/Sequence::1","id":"Sequence","tree":"Main","from":"IDLE","to":"RUNNING"}
// t_us counts from when the logger was attached.
class JsonLinesLogger {
 public:
  JsonLinesLogger(const Tree& tree, const std::string& path);  // throws Error if it cannot write
  ~JsonLinesLogger();
  JsonLinesLogger(const JsonLinesLogger&) = delete;
  JsonLinesLogger& operator=(const JsonLinesLogger&) = delete;
  void flush();  // throws Error if the file could not be written

 private:
  const Tree& tree_;
  std::string path_;
  int observer_id_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  std::ofstream out_;
};

// The ID of the <BehaviorTree> the node belongs to (the subtree instance's, for nodes inside a
// SubTree); empty if the node is not part of the tree.
const std::string& treeIdOf(const Tree& tree, const TreeNode& node);

// Ticks per node, for profiling: the node's path and how often it was ticked.
struct NodeTickCount {
  std::string path;
  std::uint64_t ticks;
};
std::vector<NodeTickCount> tickCounts(const Tree& tree);

}  // namespace tactex::bt
