#include "tactex/executive/loggers.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string_view>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/json.hpp"

namespace tactex::bt {
namespace {

std::int64_t microsecondsSince(std::chrono::steady_clock::time_point start,
                               std::chrono::steady_clock::time_point time) {
  return std::chrono::duration_cast<std::chrono::microseconds>(time - start).count();
}

std::string consoleLine(const Transition& transition, std::chrono::steady_clock::time_point start) {
  const double ms = static_cast<double>(microsecondsSince(start, transition.time)) / 1000.0;
  char time_text[32];
  std::snprintf(time_text, sizeof(time_text), "%8.3f ms  ", ms);
  std::string line = time_text;
  line += transition.node->path();
  line += "  ";
  line += toString(transition.previous);
  line += " -> ";
  line += toString(transition.current);
  line += '\n';
  return line;
}

void appendJsonField(std::string& out, std::string_view key, std::string_view value) {
  out += ",\"";
  out += key;
  out += "\":";
  appendJsonString(out, value);
}

std::string jsonLine(const Tree& tree, const Transition& transition,
                     std::chrono::steady_clock::time_point start) {
  const TreeNode& node = *transition.node;
  std::string line = "{\"t_us\":" + std::to_string(microsecondsSince(start, transition.time)) +
                     ",\"uid\":" + std::to_string(node.uid());
  appendJsonField(line, "node", node.path());
  appendJsonField(line, "id", node.registrationId());
  appendJsonField(line, "tree", treeIdOf(tree, node));
  appendJsonField(line, "from", toString(transition.previous));
  appendJsonField(line, "to", toString(transition.current));
  line += "}\n";
  return line;
}

}  // namespace

const std::string& treeIdOf(const Tree& tree, const TreeNode& node) {
  static const std::string kNone;
  const auto& subtrees = tree.subtrees();
  const std::size_t index = node.config().subtree_index;
  return index < subtrees.size() ? subtrees[index].tree_id : kNone;
}

// ---- ConsoleLogger --------------------------------------------------------------------------

ConsoleLogger::ConsoleLogger(const Tree& tree, std::ostream& out)
    : tree_(tree), observer_id_(-1), start_(std::chrono::steady_clock::now()) {
  observer_id_ = tree_.context().addObserver([this, &out](const Transition& transition) {
    const std::string line = consoleLine(transition, start_);
    std::lock_guard<std::mutex> lock(mutex_);
    out << line;
  });
}

// removeObserver waits for a notification in progress, so none can reach a destroyed logger.
ConsoleLogger::~ConsoleLogger() {
  tree_.context().removeObserver(observer_id_);
}

// ---- JsonLinesLogger ------------------------------------------------------------------------

JsonLinesLogger::JsonLinesLogger(const Tree& tree, const std::string& path)
    : tree_(tree),
      path_(path),
      observer_id_(-1),
      start_(std::chrono::steady_clock::now()),
      out_(path, std::ios::out | std::ios::trunc) {
  if (!out_) {
    throw Error("cannot open the JSON lines log '" + path_ +
                "' for writing: " + std::strerror(errno));
  }
  observer_id_ = tree_.context().addObserver([this](const Transition& transition) {
    const std::string line = jsonLine(tree_, transition, start_);
    std::lock_guard<std::mutex> lock(mutex_);
    out_ << line;
  });
}

JsonLinesLogger::~JsonLinesLogger() {
  tree_.context().removeObserver(observer_id_);
  std::lock_guard<std::mutex> lock(mutex_);
  out_.flush();  // a destructor cannot report a failed write; call flush() to see it
}

void JsonLinesLogger::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  out_.flush();
  if (!out_) throw Error("writing the JSON lines log '" + path_ + "' failed");
}

// ---- tickCounts -----------------------------------------------------------------------------

std::vector<NodeTickCount> tickCounts(const Tree& tree) {
  std::vector<NodeTickCount> counts;
  counts.reserve(tree.nodeCount());
  tree.visitNodes([&counts](TreeNode& node) { counts.push_back({node.path(), node.tickCount()}); });
  return counts;
}

}  // namespace tactex::bt
