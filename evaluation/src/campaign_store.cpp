// EVALUATION code: the campaign database (see the header).
#include "tactex/evaluation/campaign_store.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <sstream>

namespace tactex::evaluation {
namespace {

// Another process (a second shard into the same folder, a report) may hold the lock briefly.
constexpr int kBusyTimeoutMs = 30000;

constexpr const char* kSchema =
    "CREATE TABLE IF NOT EXISTS configuration(field TEXT PRIMARY KEY, position INTEGER,"
    " value TEXT NOT NULL);"
    "CREATE TABLE IF NOT EXISTS missions(mission INTEGER PRIMARY KEY, object INTEGER NOT NULL,"
    " grasp INTEGER NOT NULL, policy TEXT NOT NULL, depth_noise REAL NOT NULL,"
    " cloud_noise REAL NOT NULL, seed INTEGER NOT NULL, steps INTEGER NOT NULL,"
    " step1_success INTEGER NOT NULL, success INTEGER NOT NULL, insertion_error REAL,"
    " chosen_error REAL, wall_seconds REAL NOT NULL, outcome TEXT NOT NULL, detail TEXT,"
    " tree_status TEXT, failure_stage TEXT, stopping_rule TEXT NOT NULL, stops INTEGER NOT NULL,"
    " stopped_at_step INTEGER, truth_agreed_at_stop INTEGER, best_fit_probability REAL,"
    " simulated_seconds REAL, stage_wall_seconds TEXT, lost_in TEXT, diagnosis TEXT,"
    " UNIQUE(object, grasp, policy, depth_noise, cloud_noise));"
    "CREATE TABLE IF NOT EXISTS exploration_steps(mission INTEGER NOT NULL"
    " REFERENCES missions(mission), step INTEGER NOT NULL, points INTEGER,"
    " best_orientation INTEGER, best_fit_probability REAL, best_true_error REAL,"
    " chosen_orientation INTEGER, chosen_policy TEXT, chosen_mean REAL, chosen_stddev REAL,"
    " chosen_acquisition REAL, wall_seconds REAL, PRIMARY KEY(mission, step));"
    "CREATE TABLE IF NOT EXISTS runs(started TEXT, shard TEXT, jobs INTEGER, host TEXT);";

struct DatabaseCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StatementFinalizer {
  void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
};
using Database = std::unique_ptr<sqlite3, DatabaseCloser>;

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string hostName() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0) return "unknown";
  return name.data();
}

// One prepared statement, bound by position from 1, read by column from 0.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql, const std::string& where)
      : db_(db), where_(where) {
    sqlite3_stmt* raw = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &raw, nullptr) != SQLITE_OK) fail();
    statement_.reset(raw);
  }
  Statement& bind(int index, const std::string& text) {
    check(sqlite3_bind_text(statement_.get(), index, text.c_str(), -1, SQLITE_TRANSIENT));
    return *this;
  }
  Statement& bind(int index, std::int64_t value) {
    check(sqlite3_bind_int64(statement_.get(), index, value));
    return *this;
  }
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, double value) {
    check(sqlite3_bind_double(statement_.get(), index, value));
    return *this;
  }
  Statement& bindNull(int index) {
    check(sqlite3_bind_null(statement_.get(), index));
    return *this;
  }
  // A negative measurement means "none".
  Statement& bindMeasured(int index, double value) {
    return value < 0.0 ? bindNull(index) : bind(index, value);
  }
  // True while there is a row to read.
  bool step() {
    const int code = sqlite3_step(statement_.get());
    if (code == SQLITE_ROW) return true;
    if (code != SQLITE_DONE) fail();
    return false;
  }
  void run() {
    step();
    sqlite3_reset(statement_.get());
  }
  [[nodiscard]] bool isNull(int column) const {
    return sqlite3_column_type(statement_.get(), column) == SQLITE_NULL;
  }
  [[nodiscard]] std::string text(int column) const {
    const unsigned char* value = sqlite3_column_text(statement_.get(), column);
    return value == nullptr ? std::string() : reinterpret_cast<const char*>(value);
  }
  [[nodiscard]] std::int64_t integer(int column) const {
    return sqlite3_column_int64(statement_.get(), column);
  }
  [[nodiscard]] double real(int column) const {
    return sqlite3_column_double(statement_.get(), column);
  }
  [[nodiscard]] double measured(int column) const { return isNull(column) ? -1.0 : real(column); }

 private:
  void check(int code) const {
    if (code != SQLITE_OK) fail();
  }
  [[noreturn]] void fail() const { throw std::runtime_error(where_ + ": " + sqlite3_errmsg(db_)); }
  sqlite3* db_;
  std::string where_;
  std::unique_ptr<sqlite3_stmt, StatementFinalizer> statement_;
};

std::string formatStages(const std::map<std::string, double>& stages) {
  std::string text;
  for (const auto& [stage, seconds] : stages)
    text += (text.empty() ? "" : ";") + stage + "=" + formatNumber(seconds);
  return text;
}

std::map<std::string, double> parseStages(const std::string& text) {
  std::map<std::string, double> stages;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) continue;
    stages[item.substr(0, equals)] = std::strtod(item.c_str() + equals + 1, nullptr);
  }
  return stages;
}

std::string describeMission(const MissionRecord& record) {
  return "mission " + std::to_string(record.mission.index) + " (object " +
         std::to_string(record.mission.object) + ", grasp " + std::to_string(record.mission.grasp) +
         ", policy " + record.policy + ", depth noise " + formatNumber(record.mission.depth_noise) +
         " m, cloud noise " + formatNumber(record.mission.cloud_noise) + " m)";
}

// The first difference between two configurations, or nothing.
std::optional<std::string> firstDifference(const CampaignFields& have, const std::string& have_name,
                                           const CampaignFields& want,
                                           const std::string& want_name) {
  std::map<std::string, std::string> a(have.begin(), have.end());
  std::map<std::string, std::string> b(want.begin(), want.end());
  const auto describe = [](const std::map<std::string, std::string>& fields,
                           const std::string& field) {
    const auto it = fields.find(field);
    return it == fields.end() ? std::string("(no such field)") : "'" + it->second + "'";
  };
  for (const auto& [field, value] : want) {
    if (a.count(field) == 0 || a.at(field) != value) {
      return "field '" + field + "': " + have_name + " has " + describe(a, field) + ", " +
             want_name + " has " + describe(b, field);
    }
  }
  for (const auto& [field, value] : have) {
    if (b.count(field) == 0) {
      return "field '" + field + "': " + have_name + " has '" + value + "', " + want_name +
             " has none";
    }
  }
  return std::nullopt;
}

}  // namespace

struct CampaignStore::Impl {
  std::filesystem::path path;
  Database db;
  std::mutex mutex;

  Impl(std::filesystem::path path_in, bool create) : path(std::move(path_in)) {
    sqlite3* raw = nullptr;
    const int flags =
        SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX;
    const int code = sqlite3_open_v2(path.string().c_str(), &raw, flags, nullptr);
    db.reset(raw);
    if (code != SQLITE_OK) {
      throw std::runtime_error("cannot open " + path.string() + ": " +
                               (raw ? sqlite3_errmsg(raw) : "out of memory"));
    }
    sqlite3_busy_timeout(db.get(), kBusyTimeoutMs);
    // The rollback journal (not WAL) works on network file systems too; a process killed in
    // the middle of a transaction leaves a hot journal that the next open rolls back.
    exec("PRAGMA journal_mode=DELETE; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
  }

  void exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : sqlite3_errmsg(db.get());
      sqlite3_free(message);
      throw std::runtime_error(path.string() + ": " + text);
    }
  }

  Statement statement(const std::string& sql) { return Statement(db.get(), sql, path.string()); }

  CampaignFields readFields() {
    Statement select = statement("SELECT field, value FROM configuration ORDER BY position");
    CampaignFields fields;
    while (select.step())
      fields.emplace_back(select.text(0), select.text(1));
    return fields;
  }

  bool holdsMission(int index) {
    Statement select = statement("SELECT 1 FROM missions WHERE mission = ?");
    select.bind(1, index);
    return select.step();
  }

  // Inside a transaction the caller holds.
  void insert(const MissionRecord& r) {
    if (holdsMission(r.mission.index)) {
      throw CampaignMismatch(path.string() + " already holds " + describeMission(r));
    }
    Statement mission = statement(
        "INSERT INTO missions VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    mission.bind(1, r.mission.index)
        .bind(2, static_cast<std::int64_t>(r.mission.object))
        .bind(3, r.mission.grasp)
        .bind(4, r.policy)
        .bind(5, r.mission.depth_noise)
        .bind(6, r.mission.cloud_noise)
        .bind(7, static_cast<std::int64_t>(r.mission.seed))
        .bind(8, r.steps)
        .bind(9, r.step1_success ? 1 : 0)
        .bind(10, r.success ? 1 : 0)
        .bindMeasured(11, r.insertion_error)
        .bindMeasured(12, r.chosen_error)
        .bind(13, r.wall_seconds)
        .bind(14, r.outcome)
        .bind(15, r.detail)
        .bind(16, r.tree_status)
        .bind(17, r.failure_stage)
        .bind(18, r.stopping_rule)
        .bind(19, r.stops);
    if (r.stopped_at_step) {
      mission.bind(20, *r.stopped_at_step);
    } else {
      mission.bindNull(20);
    }
    if (r.truth_agreed_at_stop) {
      mission.bind(21, *r.truth_agreed_at_stop ? 1 : 0);
    } else {
      mission.bindNull(21);
    }
    mission.bind(22, r.best_fit_probability)
        .bind(23, r.simulated_seconds)
        .bind(24, formatStages(r.stage_wall_seconds))
        .bind(25, r.lost_in)
        .bind(26, r.diagnosis);
    mission.run();
    Statement step = statement("INSERT INTO exploration_steps VALUES(?,?,?,?,?,?,?,?,?,?,?,?)");
    for (const StepRecord& s : r.step_records) {
      step.bind(1, r.mission.index)
          .bind(2, s.step)
          .bind(3, s.points)
          .bind(4, s.best_orientation)
          .bind(5, s.best_fit_probability)
          .bindMeasured(6, s.best_true_error);
      if (s.chosen_orientation >= 0) {
        step.bind(7, s.chosen_orientation)
            .bind(8, s.chosen_policy)
            .bind(9, s.chosen_mean)
            .bind(10, s.chosen_stddev)
            .bind(11, s.chosen_acquisition);
      } else {
        step.bindNull(7).bindNull(8).bindNull(9).bindNull(10).bindNull(11);
      }
      step.bind(12, s.wall_seconds);
      step.run();
    }
  }

  // Runs `work` in one write transaction, rolled back if it throws.
  template <typename Work>
  void transaction(Work&& work) {
    exec("BEGIN IMMEDIATE");
    try {
      work();
      exec("COMMIT");
    } catch (...) {
      sqlite3_exec(db.get(), "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
  }
};

CampaignStore::CampaignStore(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
CampaignStore::CampaignStore(CampaignStore&&) noexcept = default;
CampaignStore& CampaignStore::operator=(CampaignStore&&) noexcept = default;
CampaignStore::~CampaignStore() = default;

std::filesystem::path CampaignStore::databasePath(const std::filesystem::path& dir) {
  return dir / "campaign.sqlite";
}

CampaignStore CampaignStore::create(const std::filesystem::path& dir,
                                    const CampaignFields& fields) {
  std::filesystem::create_directories(dir);
  auto impl = std::make_unique<Impl>(databasePath(dir), true);
  impl->transaction([&] {
    impl->exec(kSchema);
    const CampaignFields held = impl->readFields();
    if (held.empty()) {
      Statement insert = impl->statement("INSERT INTO configuration VALUES(?,?,?)");
      for (std::size_t i = 0; i < fields.size(); ++i) {
        insert.bind(1, fields[i].first)
            .bind(2, static_cast<int>(i))
            .bind(3, fields[i].second)
            .run();
      }
    } else if (const auto difference =
                   firstDifference(held, "the database", fields, "this command")) {
      throw CampaignMismatch(impl->path.string() + " holds another campaign: " + *difference +
                             " (use another --out folder, or the same configuration)");
    }
  });
  return CampaignStore(std::move(impl));
}

CampaignStore CampaignStore::open(const std::filesystem::path& dir) {
  const std::filesystem::path path = databasePath(dir);
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error("no campaign database " + path.string());
  }
  auto impl = std::make_unique<Impl>(path, false);
  if (impl->readFields().empty()) {
    throw std::runtime_error(path.string() + " holds no campaign configuration");
  }
  return CampaignStore(std::move(impl));
}

const std::filesystem::path& CampaignStore::path() const {
  return impl_->path;
}

CampaignFields CampaignStore::fields() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->readFields();
}

std::set<int> CampaignStore::recordedMissions() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select = impl_->statement("SELECT mission FROM missions");
  std::set<int> done;
  while (select.step())
    done.insert(static_cast<int>(select.integer(0)));
  return done;
}

std::vector<MissionRecord> CampaignStore::missions() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<MissionRecord> records;
  std::map<int, std::size_t> by_index;
  Statement select = impl_->statement(
      "SELECT mission, object, grasp, policy, depth_noise, cloud_noise, seed, steps,"
      " step1_success, success, insertion_error, chosen_error, wall_seconds, outcome, detail,"
      " tree_status, failure_stage, stopping_rule, stops, stopped_at_step, truth_agreed_at_stop,"
      " best_fit_probability, simulated_seconds, stage_wall_seconds, lost_in, diagnosis"
      " FROM missions"
      " ORDER BY mission");
  while (select.step()) {
    MissionRecord r;
    r.mission.index = static_cast<int>(select.integer(0));
    r.mission.object = static_cast<std::uint64_t>(select.integer(1));
    r.mission.grasp = static_cast<int>(select.integer(2));
    r.policy = select.text(3);
    r.mission.depth_noise = select.real(4);
    r.mission.cloud_noise = select.real(5);
    r.mission.seed = static_cast<std::uint64_t>(select.integer(6));
    r.steps = static_cast<int>(select.integer(7));
    r.step1_success = select.integer(8) != 0;
    r.success = select.integer(9) != 0;
    r.insertion_error = select.measured(10);
    r.chosen_error = select.measured(11);
    r.wall_seconds = select.real(12);
    r.outcome = select.text(13);
    r.detail = select.text(14);
    r.tree_status = select.text(15);
    r.failure_stage = select.text(16);
    r.stopping_rule = select.text(17);
    r.stops = static_cast<int>(select.integer(18));
    if (!select.isNull(19)) r.stopped_at_step = static_cast<int>(select.integer(19));
    if (!select.isNull(20)) r.truth_agreed_at_stop = select.integer(20) != 0;
    r.best_fit_probability = select.real(21);
    r.simulated_seconds = select.real(22);
    r.stage_wall_seconds = parseStages(select.text(23));
    r.lost_in = select.text(24);
    r.diagnosis = select.text(25);
    by_index[r.mission.index] = records.size();
    records.push_back(std::move(r));
  }
  Statement steps = impl_->statement(
      "SELECT mission, step, points, best_orientation, best_fit_probability, best_true_error,"
      " chosen_orientation, chosen_policy, chosen_mean, chosen_stddev, chosen_acquisition,"
      " wall_seconds FROM exploration_steps ORDER BY mission, step");
  while (steps.step()) {
    StepRecord s;
    s.step = static_cast<int>(steps.integer(1));
    s.points = static_cast<int>(steps.integer(2));
    s.best_orientation = static_cast<int>(steps.integer(3));
    s.best_fit_probability = steps.real(4);
    s.best_true_error = steps.measured(5);
    if (!steps.isNull(6)) {
      s.chosen_orientation = static_cast<int>(steps.integer(6));
      s.chosen_policy = steps.text(7);
      s.chosen_mean = steps.real(8);
      s.chosen_stddev = steps.real(9);
      s.chosen_acquisition = steps.real(10);
    }
    s.wall_seconds = steps.real(11);
    const auto it = by_index.find(static_cast<int>(steps.integer(0)));
    if (it != by_index.end()) records[it->second].step_records.push_back(s);
  }
  return records;
}

std::vector<std::vector<std::string>> CampaignStore::runs() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  Statement select = impl_->statement("SELECT started, shard, jobs, host FROM runs ORDER BY rowid");
  std::vector<std::vector<std::string>> rows;
  while (select.step())
    rows.push_back({select.text(0), select.text(1), select.text(2), select.text(3)});
  return rows;
}

void CampaignStore::record(const MissionRecord& record) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->transaction([&] { impl_->insert(record); });
}

void CampaignStore::noteRun(const std::string& shard, int jobs) {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->statement("INSERT INTO runs VALUES(?,?,?,?)")
      .bind(1, utcNow())
      .bind(2, shard)
      .bind(3, jobs)
      .bind(4, hostName())
      .run();
}

int mergeCampaigns(const std::filesystem::path& out,
                   const std::vector<std::filesystem::path>& inputs) {
  if (inputs.empty()) throw std::invalid_argument("merge: no input folders");
  std::vector<CampaignStore> stores;
  for (const std::filesystem::path& input : inputs) {
    stores.push_back(CampaignStore::open(input));
    if (std::filesystem::exists(CampaignStore::databasePath(out)) &&
        std::filesystem::equivalent(CampaignStore::databasePath(out),
                                    CampaignStore::databasePath(input))) {
      throw CampaignMismatch("merge: the output folder " + out.string() + " is also an input");
    }
  }
  const CampaignFields fields = stores.front().fields();
  for (std::size_t i = 1; i < stores.size(); ++i) {
    if (const auto difference = firstDifference(fields, inputs.front().string(), stores[i].fields(),
                                                inputs[i].string())) {
      throw CampaignMismatch("merge: the campaigns differ in " + *difference);
    }
  }
  // Which folder holds which mission, to name both when one appears twice.
  std::map<int, std::string> holder;
  if (std::filesystem::exists(CampaignStore::databasePath(out))) {
    const CampaignStore existing = CampaignStore::open(out);
    if (const auto difference =
            firstDifference(existing.fields(), out.string(), fields, inputs.front().string())) {
      throw CampaignMismatch("merge: the output folder holds another campaign: " + *difference);
    }
    for (const int index : existing.recordedMissions())
      holder[index] = out.string() + " (the output)";
  }
  std::vector<std::vector<MissionRecord>> records;
  for (std::size_t i = 0; i < stores.size(); ++i) {
    records.push_back(stores[i].missions());
    for (const MissionRecord& record : records.back()) {
      const auto [it, added] = holder.emplace(record.mission.index, inputs[i].string());
      if (!added) {
        throw CampaignMismatch("merge: " + describeMission(record) + " is in both " + it->second +
                               " and " + inputs[i].string());
      }
    }
  }
  CampaignStore merged = CampaignStore::create(out, fields);
  int copied = 0;
  {
    const std::lock_guard<std::mutex> lock(merged.impl_->mutex);
    merged.impl_->transaction([&] {
      for (std::size_t i = 0; i < stores.size(); ++i) {
        for (const MissionRecord& record : records[i]) {
          merged.impl_->insert(record);
          ++copied;
        }
        Statement insert = merged.impl_->statement("INSERT INTO runs VALUES(?,?,?,?)");
        for (const auto& run : stores[i].runs()) {
          insert.bind(1, run[0])
              .bind(2, run[1])
              .bind(3, static_cast<std::int64_t>(std::stoll(run[2])))
              .bind(4, run[3]);
          insert.run();
        }
      }
    });
  }
  return copied;
}

}  // namespace tactex::evaluation
