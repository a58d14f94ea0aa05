#include "tactex/executive/loggers.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string_view>

#include "tactex/executive/errors.hpp"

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

// Length of the well-formed UTF-8 sequence that starts at text[i], or 0 if there is none: JSON
// must be valid UTF-8, and node names come from XML that nobody validated.
std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char second_min = 0x80;
  unsigned char second_max = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) second_min = 0xA0;  // overlong
    if (lead == 0xED) second_max = 0x9F;  // UTF-16 surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) second_min = 0x90;  // overlong
    if (lead == 0xF4) second_max = 0x8F;  // beyond U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < second_min || byte(i + 1) > second_max) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return length;
}

void appendEscapedAscii(std::string& out, char c) {
  switch (c) {
    case '"':
      out += "\\\"";
      return;
    case '\\':
      out += "\\\\";
      return;
    case '\b':
      out += "\\b";
      return;
    case '\f':
      out += "\\f";
      return;
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default:
      break;
  }
  const auto code = static_cast<unsigned char>(c);
  if (code < 0x20 || code == 0x7F) {
    char escaped[8];
    std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(code));
    out += escaped;
  } else {
    out += c;
  }
}

void appendJsonString(std::string& out, std::string_view text) {
  out += '"';
  std::size_t i = 0;
  while (i < text.size()) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      appendEscapedAscii(out, text[i]);
      ++i;
      continue;
    }
    const std::size_t length = utf8SequenceLength(text, i);
    if (length == 0) {
      out += "\\ufffd";  // a stray byte becomes the replacement character
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
  }
  out += '"';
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
