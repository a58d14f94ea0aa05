#include "tactex/executive/blackboard.hpp"

#include <algorithm>

#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

bool sameDeclaredType(const PortType& a, const PortType& b) {
  return a.type == b.type;
}

[[noreturn]] void throwTypeConflict(const Blackboard::Entry& entry, const PortType& requested) {
  throw LoadError("blackboard entry '" + entry.key + "' was declared with type " + entry.type.name +
                  " and is now used as " + requested.name +
                  "; once declared, an entry keeps its type");
}

// Stores value into an entry whose current value is non-empty, keeping the current kind.
void writeKeepingKind(Blackboard::Entry& entry, Value value, const EnumTable* enums) {
  const Value& current = entry.value;
  if (current.kind() == value.kind()) {
    entry.value = std::move(value);
    return;
  }
  if (current.isNumber() && value.isNumber()) {
    if (current.kind() == Value::Kind::kInt) {
      entry.value = Value(value.toInt());  // a fractional real is an error here
    } else {
      entry.value = Value(value.toReal());
    }
    return;
  }
  if (current.kind() == Value::Kind::kBool && value.isNumber()) {
    entry.value = Value(value.toBool());
    return;
  }
  if (current.kind() == Value::Kind::kBool && value.isString()) {
    bool flag = false;
    if (!parseBool(value.asStringUnchecked(), flag)) {
      throw RuntimeError("cannot store '" + value.asStringUnchecked() + "' in entry '" + entry.key +
                         "', which holds a bool (true, false, 1 or 0)");
    }
    entry.value = Value(flag);
    return;
  }
  if (current.isNumber() && value.isString()) {
    const Value number = numberFromText(value.asStringUnchecked(), enums);
    if (number.empty()) {
      throw RuntimeError("cannot store '" + value.asStringUnchecked() + "' in entry '" + entry.key +
                         "', which holds a number (numeric text, true, false or an enum name)");
    }
    entry.value =
        current.kind() == Value::Kind::kInt ? Value(number.toInt()) : Value(number.toReal());
    return;
  }
  throw RuntimeError("cannot store a value of type " + value.typeName() + " in entry '" +
                     entry.key + "', which holds a " + current.typeName());
}

}  // namespace

bool isPrivateKey(std::string_view key) {
  return !key.empty() && key.front() == '_';
}

Blackboard::Ptr Blackboard::create(Ptr parent) {
  return Ptr(new Blackboard(std::move(parent)));
}

Blackboard& Blackboard::root() {
  Blackboard* board = this;
  while (board->parent_)
    board = board->parent_.get();
  return *board;
}

Blackboard::Entry* Blackboard::findLocal(std::string_view key) {
  std::lock_guard<std::mutex> lock(storage_mutex_);
  auto it = storage_.find(std::string(key));
  return it == storage_.end() ? nullptr : it->second.get();
}

const std::string* Blackboard::remappedKey(std::string_view key) const {
  auto it = remappings_.find(std::string(key));
  return it == remappings_.end() ? nullptr : &it->second;
}

Blackboard::Entry* Blackboard::find(std::string_view key) {
  if (!key.empty() && key.front() == '@') return root().find(key.substr(1));
  Entry* local = findLocal(key);
  if (local != nullptr) return local->present ? local : nullptr;
  if (parent_) {
    if (const std::string* external = remappedKey(key)) return parent_->find(*external);
    if (auto_remap_ && !isPrivateKey(key)) return parent_->find(key);
  }
  return nullptr;
}

Blackboard::Entry& Blackboard::ensure(std::string_view key, const PortType& type) {
  if (!key.empty() && key.front() == '@') return root().ensure(key.substr(1), type);
  if (Entry* local = findLocal(key)) {
    std::lock_guard<std::mutex> lock(local->mutex);
    if (!local->present) {
      local->present = true;
      local->type = type;
      local->value = Value();
    } else if (!type.isAny()) {
      if (local->type.isAny()) {
        // A script created it untyped; the first typed user declares it (the value stays).
        if (local->value.empty()) local->type = type;
      } else if (!sameDeclaredType(local->type, type) && !local->type.isString()) {
        throwTypeConflict(*local, type);
      }
    }
    return *local;
  }
  if (parent_) {
    if (const std::string* external = remappedKey(key)) return parent_->ensure(*external, type);
    if (auto_remap_ && !isPrivateKey(key)) return parent_->ensure(key, type);
  }
  std::lock_guard<std::mutex> lock(storage_mutex_);
  auto& slot = storage_[std::string(key)];
  if (!slot) {
    slot = std::make_unique<Entry>();
    slot->key = std::string(key);
    slot->type = type;
  }
  return *slot;
}

Value Blackboard::get(std::string_view key) {
  Entry* entry = find(key);
  return entry == nullptr ? Value() : read(*entry);
}

void Blackboard::set(std::string_view key, Value value) {
  write(ensure(key), std::move(value));
}

void Blackboard::unset(std::string_view key) {
  Entry* entry = find(key);
  if (entry == nullptr) return;
  std::lock_guard<std::mutex> lock(entry->mutex);
  entry->present = false;
  entry->value = Value();
  entry->type = PortType{};
  ++entry->sequence;
}

void Blackboard::addRemapping(std::string_view internal, std::string_view external) {
  remappings_[std::string(internal)] = std::string(external);
}

std::vector<std::string> Blackboard::keys() const {
  std::vector<std::string> out;
  std::lock_guard<std::mutex> lock(storage_mutex_);
  for (const auto& [key, entry] : storage_) {
    if (entry->present) out.push_back(key);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Blackboard::write(Entry& entry, Value value, const EnumTable* enums) {
  if (value.empty()) throw RuntimeError("cannot store an empty value in entry '" + entry.key + "'");
  std::lock_guard<std::mutex> lock(entry.mutex);
  if (entry.value.empty()) {
    if (!entry.type.isAny() && !entry.type.isString() && entry.type.parse && value.isString()) {
      entry.value = entry.type.parseLiteral(value.asStringUnchecked());
    } else {
      entry.value = std::move(value);
    }
  } else {
    writeKeepingKind(entry, std::move(value), enums);
  }
  ++entry.sequence;
}

void Blackboard::writeTyped(Entry& entry, Value value, const PortType& type) {
  if (value.empty()) throw RuntimeError("cannot store an empty value in entry '" + entry.key + "'");
  std::lock_guard<std::mutex> lock(entry.mutex);
  if (entry.type.isAny() || sameDeclaredType(entry.type, type) || type.isAny()) {
    if (entry.type.isAny() && !type.isAny()) entry.type = type;
    entry.value = std::move(value);
  } else if (value.isString() && entry.type.parse) {
    entry.value = entry.type.parseLiteral(value.asStringUnchecked());
  } else if (entry.type.isString()) {
    entry.value = Value(value.toString());
  } else if (value.isNumber() && !entry.value.empty() && entry.value.isNumber()) {
    writeKeepingKind(entry, std::move(value), nullptr);
  } else {
    throwTypeConflict(entry, type);
  }
  ++entry.sequence;
}

Value Blackboard::read(const Entry& entry) {
  std::lock_guard<std::mutex> lock(entry.mutex);
  return entry.value;
}

}  // namespace tactex::bt
