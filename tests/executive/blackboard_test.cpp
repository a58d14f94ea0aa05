// Blackboard: entries, remapping to the parent, '@' to the root, autoremap, unset, type locking
// and thread safety.
#include "tactex/executive/blackboard.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

constexpr int kThreads = 4;

// ---- create / find / ensure --------------------------------------------------------------

TEST(BlackboardEntries, FindReturnsNullForMissingKeys) {
  auto board = Blackboard::create();
  EXPECT_EQ(board->find("missing"), nullptr);
  EXPECT_TRUE(board->get("missing").empty());
  EXPECT_FALSE(board->get<int>("missing").has_value());
  EXPECT_TRUE(board->keys().empty());
  EXPECT_EQ(board->parent(), nullptr);
}

TEST(BlackboardEntries, EnsureCreatesAnEmptyEntryOnce) {
  auto board = Blackboard::create();
  Blackboard::Entry& entry = board->ensure("a");
  EXPECT_EQ(entry.key, "a");
  EXPECT_TRUE(entry.value.empty());
  EXPECT_TRUE(entry.type.isAny());
  EXPECT_EQ(board->find("a"), &entry);
  EXPECT_EQ(&board->ensure("a"), &entry);
  EXPECT_EQ(board->keys(), std::vector<std::string>{"a"});
  // The entry exists but holds nothing yet.
  EXPECT_TRUE(board->get("a").empty());
}

TEST(BlackboardEntries, SetAndGet) {
  auto board = Blackboard::create();
  board->set("n", Value(5));
  board->set("s", Value("hello"));
  board->set("r", Value(0.5));
  EXPECT_EQ(board->get("n"), Value(5));
  EXPECT_EQ(board->get<int>("n"), 5);
  EXPECT_EQ(board->get<std::string>("s"), "hello");
  EXPECT_DOUBLE_EQ(*board->get<double>("r"), 0.5);
  EXPECT_EQ(board->get<std::string>("n"), "5");
  EXPECT_EQ(board->keys(), (std::vector<std::string>{"n", "r", "s"}));
}

TEST(BlackboardEntries, WritesBumpTheSequence) {
  auto board = Blackboard::create();
  board->set("k", Value(1));
  const std::uint64_t first = board->find("k")->sequence;
  board->set("k", Value(2));
  board->set("k", Value(3));
  EXPECT_EQ(board->find("k")->sequence, first + 2);
}

TEST(BlackboardEntries, EmptyValueCannotBeStored) {
  auto board = Blackboard::create();
  EXPECT_THROW(board->set("k", Value()), RuntimeError);
}

TEST(BlackboardEntries, TypedSetAndGetOfUserTypes) {
  auto board = Blackboard::create();
  board->setTyped("list", std::vector<int>{1, 2, 3});
  const auto list = board->get<std::vector<int>>("list");
  ASSERT_TRUE(list.has_value());
  EXPECT_EQ(*list, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(board->find("list")->type.type, std::type_index(typeid(std::vector<int>)));
}

// ---- script write rules (Blackboard::set) --------------------------------------------------

TEST(BlackboardWrites, IntegerEntryStaysInteger) {
  auto board = Blackboard::create();
  board->set("i", Value(3));
  board->set("i", Value(2.0));
  ASSERT_EQ(board->get("i").kind(), Value::Kind::kInt);
  EXPECT_EQ(board->get("i").asIntUnchecked(), 2);
  EXPECT_THROW(board->set("i", Value(2.5)), std::exception);
  EXPECT_EQ(board->get("i"), Value(2)) << "a rejected write must not change the entry";
}

TEST(BlackboardWrites, RealEntryTakesIntegersAsReals) {
  auto board = Blackboard::create();
  board->set("d", Value(1.5));
  board->set("d", Value(3));
  ASSERT_EQ(board->get("d").kind(), Value::Kind::kReal);
  EXPECT_DOUBLE_EQ(board->get("d").asRealUnchecked(), 3.0);
}

TEST(BlackboardWrites, NumericTextIntoANumberEntryIsParsed) {
  auto board = Blackboard::create();
  board->set("i", Value(1));
  board->set("i", Value("42"));
  EXPECT_EQ(board->get("i"), Value(42));
  EXPECT_THROW(board->set("i", Value("msg")), std::exception);
}

TEST(BlackboardWrites, TrueFalseAndEnumNamesIntoANumberEntryAreNumbers) {
  auto board = Blackboard::create();
  board->set("i", Value(7));
  board->set("i", Value("true"));
  EXPECT_EQ(board->get("i"), Value(1));
  board->set("d", Value(2.5));
  board->set("d", Value("false"));
  EXPECT_EQ(board->get("d"), Value(0.0));
  const EnumTable enums{{"HIGH", 3}};
  Blackboard::write(*board->find("i"), Value("HIGH"), &enums);
  EXPECT_EQ(board->get("i"), Value(3));
  EXPECT_THROW(board->set("i", Value("HIGH")), std::exception);  // no table, no names
  EXPECT_EQ(board->get("i"), Value(3));
}

TEST(BlackboardWrites, TextIntoABoolEntryIsParsed) {
  auto board = Blackboard::create();
  board->set("b", Value(true));
  board->set("b", Value("false"));
  EXPECT_EQ(board->get("b"), Value(false));
  board->set("b", Value("1"));
  EXPECT_EQ(board->get("b"), Value(true));
  EXPECT_THROW(board->set("b", Value("on")), std::exception);
  EXPECT_EQ(board->get("b"), Value(true));
}

TEST(BlackboardWrites, StringEntryRejectsNumbers) {
  auto board = Blackboard::create();
  board->set("s", Value("hello"));
  EXPECT_THROW(board->set("s", Value(1.0)), std::exception);
  board->set("s", Value("world"));
  EXPECT_EQ(board->get("s"), Value("world"));
}

TEST(BlackboardWrites, TextIntoATypedEmptyEntryUsesThePortType) {
  auto board = Blackboard::create();
  board->ensure("n", PortType::of<int>());
  board->set("n", Value("42"));
  EXPECT_EQ(board->get("n"), Value(42));
}

// ---- remapping ---------------------------------------------------------------------------

TEST(BlackboardRemapping, RemappedKeyLivesInTheParent) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  EXPECT_EQ(child->parent(), parent);
  child->addRemapping("inner", "outer");
  child->set("inner", Value(3));
  EXPECT_EQ(parent->get("outer"), Value(3));
  EXPECT_EQ(child->get("inner"), Value(3));
  EXPECT_EQ(child->find("inner"), parent->find("outer"));
  EXPECT_TRUE(child->keys().empty());
  EXPECT_EQ(parent->keys(), std::vector<std::string>{"outer"});
  parent->set("outer", Value(9));
  EXPECT_EQ(child->get("inner"), Value(9));
  EXPECT_EQ(&child->ensure("inner"), parent->find("outer"));
}

TEST(BlackboardRemapping, UnmappedKeysStayLocal) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  parent->set("x", Value(1));
  EXPECT_EQ(child->find("x"), nullptr) << "without remapping the parent is invisible";
  child->set("x", Value(2));
  EXPECT_EQ(parent->get("x"), Value(1));
  EXPECT_EQ(child->get("x"), Value(2));
  EXPECT_EQ(child->keys(), std::vector<std::string>{"x"});
}

TEST(BlackboardRemapping, ChainsThroughSeveralLevels) {
  auto root = Blackboard::create();
  auto middle = Blackboard::create(root);
  auto leaf = Blackboard::create(middle);
  middle->addRemapping("m", "r");
  leaf->addRemapping("l", "m");
  leaf->set("l", Value("deep"));
  EXPECT_EQ(root->get("r"), Value("deep"));
  EXPECT_TRUE(middle->keys().empty());
  EXPECT_TRUE(leaf->keys().empty());
  EXPECT_EQ(&root->root(), root.get());
  EXPECT_EQ(&leaf->root(), root.get());
}

TEST(BlackboardRemapping, AtKeyAddressesTheRoot) {
  auto root = Blackboard::create();
  auto middle = Blackboard::create(root);
  auto leaf = Blackboard::create(middle);
  leaf->set("g", Value("local"));
  leaf->set("@g", Value("global"));
  EXPECT_EQ(root->get("g"), Value("global"));
  EXPECT_EQ(leaf->get("g"), Value("local"));
  EXPECT_EQ(leaf->get("@g"), Value("global"));
  EXPECT_EQ(middle->get("@g"), Value("global"));
  EXPECT_EQ(leaf->find("@g"), root->find("g"));
  EXPECT_EQ(middle->find("g"), nullptr);
  EXPECT_EQ(root->get("@g"), Value("global"));
}

TEST(BlackboardRemapping, AutoremapForwardsPublicKeysOnly) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->setAutoRemap(true);
  parent->set("shared", Value(1));
  parent->set("_hidden", Value(2));
  EXPECT_EQ(child->get("shared"), Value(1));
  EXPECT_EQ(child->find("_hidden"), nullptr) << "private keys are not forwarded";
  child->set("created", Value(3));
  EXPECT_EQ(parent->get("created"), Value(3)) << "new public keys are created in the parent";
  child->set("_private", Value(4));
  EXPECT_EQ(parent->find("_private"), nullptr);
  EXPECT_EQ(child->get("_private"), Value(4));
  EXPECT_EQ(child->keys(), std::vector<std::string>{"_private"});
  EXPECT_TRUE(isPrivateKey("_private"));
  EXPECT_FALSE(isPrivateKey("public"));
  EXPECT_FALSE(isPrivateKey(""));
}

TEST(BlackboardRemapping, ExplicitRemappingWinsOverAutoremap) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->setAutoRemap(true);
  child->addRemapping("a", "b");
  child->set("a", Value(5));
  EXPECT_EQ(parent->get("b"), Value(5));
  EXPECT_EQ(parent->find("a"), nullptr);
}

TEST(BlackboardRemapping, LocalEntryShadowsAutoremap) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->set("k", Value("mine"));
  child->setAutoRemap(true);
  parent->set("k", Value("theirs"));
  EXPECT_EQ(child->get("k"), Value("mine"));
}

// ---- unset -------------------------------------------------------------------------------

TEST(BlackboardUnset, RemovesTheEntry) {
  auto board = Blackboard::create();
  board->set("a", Value(1));
  board->set("b", Value(2));
  Blackboard::Entry* before = board->find("a");
  board->unset("a");
  EXPECT_EQ(board->find("a"), nullptr);
  EXPECT_TRUE(board->get("a").empty());
  EXPECT_EQ(board->keys(), std::vector<std::string>{"b"});
  // Writing again brings it back, empty of its old value and type.
  Blackboard::Entry& again = board->ensure("a");
  EXPECT_EQ(&again, before) << "entries are never freed, so cached pointers stay valid";
  EXPECT_TRUE(again.value.empty());
  board->set("a", Value("text"));
  EXPECT_EQ(board->get("a"), Value("text")) << "after unset, the old integer kind is gone";
}

TEST(BlackboardUnset, MissingKeyIsANoOp) {
  auto board = Blackboard::create();
  EXPECT_NO_THROW(board->unset("never"));
  EXPECT_TRUE(board->keys().empty());
}

TEST(BlackboardUnset, ForgetsTheDeclaredType) {
  auto board = Blackboard::create();
  board->ensure("n", PortType::of<int>());
  board->unset("n");
  EXPECT_NO_THROW(board->ensure("n", PortType::of<double>()));
}

// ---- type locking ------------------------------------------------------------------------

TEST(BlackboardTypes, TypedEntryRejectsAnotherType) {
  auto board = Blackboard::create();
  Blackboard::Entry& entry = board->ensure("n", PortType::of<int>());
  EXPECT_EQ(entry.type.name, "int");
  EXPECT_NO_THROW(board->ensure("n", PortType::of<int>()));
  EXPECT_NO_THROW(board->ensure("n")) << "an untyped user accepts anything";
  try {
    board->ensure("n", PortType::of<double>());
    FAIL() << "an int entry accepted a double port";
  } catch (const LoadError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'n'"), std::string::npos) << message;
    EXPECT_NE(message.find("int"), std::string::npos) << message;
    EXPECT_NE(message.find("double"), std::string::npos) << message;
  }
  EXPECT_EQ(entry.type.name, "int") << "the failed request must not change the type";
}

TEST(BlackboardTypes, StringEntryIsAUniversalDonor) {
  auto board = Blackboard::create();
  board->ensure("s", PortType::of<std::string>());
  EXPECT_NO_THROW(board->ensure("s", PortType::of<int>()));
  EXPECT_NO_THROW(board->ensure("s", PortType::of<double>()));
}

TEST(BlackboardTypes, UntypedEmptyEntryTakesTheFirstType) {
  auto board = Blackboard::create();
  board->ensure("k");
  board->ensure("k", PortType::of<int>());
  EXPECT_EQ(board->find("k")->type.name, "int");
  EXPECT_THROW(board->ensure("k", PortType::of<double>()), LoadError);
}

TEST(BlackboardTypes, TypedWriteOfAnIncompatibleTypeIsALoadError) {
  auto board = Blackboard::create();
  board->ensure("n", PortType::of<int>());
  EXPECT_THROW(board->setTyped("n", std::vector<int>{1}), LoadError);
  EXPECT_TRUE(board->get("n").empty());
}

TEST(BlackboardTypes, TypeLockingFollowsRemapping) {
  auto parent = Blackboard::create();
  auto child = Blackboard::create(parent);
  child->addRemapping("inner", "outer");
  parent->ensure("outer", PortType::of<int>());
  EXPECT_THROW(child->ensure("inner", PortType::of<double>()), LoadError);
  EXPECT_NO_THROW(child->ensure("inner", PortType::of<int>()));
}

// ---- concurrency -------------------------------------------------------------------------

TEST(BlackboardConcurrency, CountersUnderEntryLocksDoNotLoseUpdates) {
  auto board = Blackboard::create();
  board->set("counter", Value(0));
  constexpr int kIncrements = 20000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&board] {
      for (int i = 0; i < kIncrements; ++i) {
        Blackboard::Entry* entry = board->find("counter");
        std::lock_guard<std::mutex> lock(entry->mutex);
        entry->value = Value(entry->value.asIntUnchecked() + 1);
        ++entry->sequence;
      }
    });
  }
  for (auto& thread : threads)
    thread.join();
  EXPECT_EQ(board->get("counter"), Value(std::int64_t{kThreads} * kIncrements));
}

TEST(BlackboardConcurrency, ConcurrentSetAndGetSeeWholeValues) {
  auto board = Blackboard::create();
  constexpr std::size_t kLength = 256;
  board->set("text", Value(std::string(kLength, 'a')));
  const std::uint64_t start_sequence = board->find("text")->sequence;
  constexpr int kWrites = 5000;
  std::atomic<int> torn{0};
  std::atomic<int> reads{0};
  std::atomic<bool> writers_done{false};
  std::vector<std::thread> writers;
  for (int t = 0; t < 2; ++t) {
    writers.emplace_back([&board, t] {
      for (int i = 0; i < kWrites; ++i) {
        board->set("text", Value(std::string(kLength, static_cast<char>('b' + t + 2 * (i % 4)))));
      }
    });
  }
  std::vector<std::thread> readers;
  for (int t = 0; t < 2; ++t) {
    readers.emplace_back([&] {
      do {
        const Value v = board->get("text");
        const std::string& s = v.asStringUnchecked();
        if (s.size() != kLength || s.find_first_not_of(s.front()) != std::string::npos) ++torn;
        ++reads;
      } while (!writers_done.load());
    });
  }
  for (auto& w : writers)
    w.join();
  writers_done = true;
  for (auto& r : readers)
    r.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(board->find("text")->sequence, start_sequence + 2 * kWrites)
      << "every write bumps the sequence exactly once";
}

TEST(BlackboardConcurrency, ConcurrentCreationOfKeys) {
  auto board = Blackboard::create();
  constexpr int kKeysPerThread = 500;
  std::vector<std::thread> threads;
  std::vector<Blackboard::Entry*> shared(kThreads, nullptr);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&board, &shared, t] {
      for (int i = 0; i < kKeysPerThread; ++i) {
        board->set("t" + std::to_string(t) + "_" + std::to_string(i), Value(i));
      }
      shared[t] = &board->ensure("common");
    });
  }
  for (auto& thread : threads)
    thread.join();
  EXPECT_EQ(board->keys().size(), static_cast<std::size_t>(kThreads * kKeysPerThread + 1));
  for (int t = 1; t < kThreads; ++t)
    EXPECT_EQ(shared[t], shared[0]) << "one entry per key";
  EXPECT_EQ(board->get("t3_499"), Value(499));
}

TEST(BlackboardConcurrency, ChildBoardsWriteTheParentEntryConsistently) {
  auto parent = Blackboard::create();
  parent->set("total", Value(0));
  std::vector<Blackboard::Ptr> children;
  for (int t = 0; t < kThreads; ++t) {
    auto child = Blackboard::create(parent);
    child->addRemapping("mine", "total");
    children.push_back(child);
  }
  constexpr int kIncrements = 5000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([child = children[t]] {
      Blackboard::Entry& entry = child->ensure("mine");
      for (int i = 0; i < kIncrements; ++i) {
        std::lock_guard<std::mutex> lock(entry.mutex);
        entry.value = Value(entry.value.asIntUnchecked() + 1);
      }
    });
  }
  for (auto& thread : threads)
    thread.join();
  EXPECT_EQ(parent->get("total"), Value(kThreads * kIncrements));
}

}  // namespace
}  // namespace tactex::bt
