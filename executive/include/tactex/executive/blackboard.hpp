// Hierarchical key-value store shared by the nodes of a tree; one per (sub)tree instance.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tactex/executive/convert.hpp"
#include "tactex/executive/ports.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt {

// Keys that start with '_' are private to their blackboard: _autoremap does not forward them.
bool isPrivateKey(std::string_view key);

class Blackboard : public std::enable_shared_from_this<Blackboard> {
 public:
  using Ptr = std::shared_ptr<Blackboard>;

  // One named slot. Entries are never freed while the blackboard lives (unset only marks them
  // absent), so nodes and scripts may cache Entry pointers after the first lookup.
  struct Entry {
    std::string key;
    PortType type;  // declared type; AnyType until a typed port or output fixes it
    Value value;
    std::uint64_t sequence = 0;  // bumped on every write
    bool present = true;
    mutable std::mutex mutex;
  };

  static Ptr create(Ptr parent = nullptr);

  // The entry a key names here, following remappings to the parent and "@key" to the root;
  // nullptr when there is none (or it was unset).
  Entry* find(std::string_view key);
  // Like find, but creates the entry (where the remapping leads) when missing. A typed request
  // for an entry already declared with another type is a LoadError.
  Entry& ensure(std::string_view key, const PortType& type = PortType{});

  // Copy of the value under the entry's lock; empty when the key does not exist.
  Value get(std::string_view key);
  template <typename T>
  std::optional<T> get(std::string_view key) {
    Value v = get(key);
    if (v.empty()) return std::nullopt;
    return fromValue<T>(v);
  }
  // Writes a value, creating the entry if needed, with the same type rules as a script.
  void set(std::string_view key, Value value);
  template <typename T>
  void setTyped(std::string_view key, T value) {
    writeTyped(ensure(key), toValue(std::move(value)), PortType::of<T>());
  }
  void unset(std::string_view key);

  // "internal" in this blackboard stands for "external" in the parent.
  void addRemapping(std::string_view internal, std::string_view external);
  void setAutoRemap(bool enabled) { auto_remap_ = enabled; }
  [[nodiscard]] const Ptr& parent() const { return parent_; }
  Blackboard& root();

  // The keys of this blackboard's own entries that exist, sorted.
  [[nodiscard]] std::vector<std::string> keys() const;

  // Script semantics: a first write takes any type; later writes keep an entry's kind
  // (numbers convert, a fractional real into an integer is an error, a string into a number
  // entry is numeric text, true, false or one of enums' names, a string into a bool entry is
  // true, false, 1 or 0).
  static void write(Entry& entry, Value value, const EnumTable* enums = nullptr);
  // Typed-port semantics: an untyped entry takes the port's type; a typed one converts or
  // rejects the value.
  static void writeTyped(Entry& entry, Value value, const PortType& type);
  static Value read(const Entry& entry);

 private:
  explicit Blackboard(Ptr parent) : parent_(std::move(parent)) {}
  Entry* findLocal(std::string_view key);
  const std::string* remappedKey(std::string_view key) const;

  Ptr parent_;
  bool auto_remap_ = false;
  mutable std::mutex storage_mutex_;
  std::unordered_map<std::string, std::unique_ptr<Entry>> storage_;
  std::unordered_map<std::string, std::string> remappings_;
};

}  // namespace tactex::bt
