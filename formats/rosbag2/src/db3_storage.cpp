#include <sqlite3.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "perspecta/data_text.hpp"
#include "perspecta/rosbag2/storage.hpp"

namespace perspecta::rosbag2 {
namespace {

// Owners of the connection and the statement: a constructor that throws half-way (a file that
// is not a database, a missing table) must still close what it opened (found by fuzz_rosbag2).
struct CloseDb {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct FinalizeStmt {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using DbHandle = std::unique_ptr<sqlite3, CloseDb>;
using StmtHandle = std::unique_ptr<sqlite3_stmt, FinalizeStmt>;

// sqlite3 storage (rosbag2_storage_sqlite3): tables topics, messages and, since Iron,
// message_definitions. Rows stream through one statement, in timestamp order.
class Db3Storage final : public Storage {
 public:
  // From a file, or from an in-memory image (`image` non-null) for fuzzing.
  Db3Storage(const std::string& name, const std::uint8_t* image, std::size_t size) : name_(name) {
    // sqlite3_open_v2 hands out a handle even when it fails: owned before it is checked.
    sqlite3* db = nullptr;
    if (image) {
      const int rc = sqlite3_open_v2(":memory:", &db, SQLITE_OPEN_READWRITE, nullptr);
      db_.reset(db);
      check(rc, "open in memory");
      auto* copy = static_cast<unsigned char*>(sqlite3_malloc64(size));
      if (!copy && size) throw std::runtime_error(name_ + ": out of memory");
      std::copy(image, image + size, copy);
      // FREEONCLOSE: sqlite owns `copy` from here on, also when it refuses it.
      check(sqlite3_deserialize(db_.get(), "main", copy, size, size,
                                SQLITE_DESERIALIZE_FREEONCLOSE | SQLITE_DESERIALIZE_READONLY),
            "load");
    } else {
      const int rc = sqlite3_open_v2(name.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
      db_.reset(db);
      check(rc, "open");
    }
    read_topics();
    read_definitions();
    messages_ = prepare("SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id");
  }

  const std::vector<TopicInfo>& topics() const override { return topics_; }

  void add_definitions(cdr::MessageRegistry& registry) const override {
    for (const auto& [type, text] : definitions_) {
      try {
        registry.add_definition(type, text);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(name_ + ": message_definitions: " + e.what());
      }
    }
  }

  std::optional<BagMessage> next() override {
    sqlite3_stmt* const stmt = messages_.get();
    const int rc = sqlite3_step(stmt);
    if (rc == SQLITE_DONE) return std::nullopt;
    if (rc != SQLITE_ROW) check(rc, "read messages");
    const sqlite3_int64 topic_id = sqlite3_column_int64(stmt, 0);
    const auto it = std::find(topic_ids_.begin(), topic_ids_.end(), topic_id);
    if (it == topic_ids_.end()) {
      throw std::runtime_error(name_ + ": a message refers to topic id " + std::to_string(topic_id) +
                               ", which the topics table lacks");
    }
    BagMessage m;
    m.topic = static_cast<std::size_t>(it - topic_ids_.begin());
    m.log_time = static_cast<std::uint64_t>(sqlite3_column_int64(stmt, 1));
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt, 2));
    if (blob) m.data.assign(blob, blob + sqlite3_column_bytes(stmt, 2));
    return m;
  }

 private:
  void check(int rc, const char* what) const {
    if (rc != SQLITE_OK) {
      // sqlite's message may quote the file's own bytes (a schema name): escaped if not UTF-8.
      throw std::runtime_error(name_ + ": sqlite3 " + what + ": " +
                               escape_invalid_utf8(db_ ? sqlite3_errmsg(db_.get()) : sqlite3_errstr(rc)));
    }
  }
  StmtHandle prepare(const char* sql) const {
    sqlite3_stmt* s = nullptr;
    const int rc = sqlite3_prepare_v2(db_.get(), sql, -1, &s, nullptr);
    StmtHandle owned(s);
    check(rc, sql);
    return owned;
  }
  static std::string text(sqlite3_stmt* s, int col) {
    const auto* t = sqlite3_column_text(s, col);
    return t ? reinterpret_cast<const char*>(t) : "";
  }

  void read_topics() {
    const StmtHandle owned = prepare("SELECT id, name, type, serialization_format FROM topics ORDER BY id");
    sqlite3_stmt* const s = owned.get();
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
      topic_ids_.push_back(sqlite3_column_int64(s, 0));
      topics_.push_back({text(s, 1), text(s, 2), text(s, 3), 0});
    }
    if (rc != SQLITE_DONE) check(rc, "read topics");
  }

  void read_definitions() {
    sqlite3_stmt* raw = nullptr;
    // Bags before Iron have no message_definitions table: the built-in definitions serve then.
    const int rc = sqlite3_prepare_v2(
        db_.get(), "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions", -1, &raw, nullptr);
    const StmtHandle owned(raw);
    if (rc != SQLITE_OK) return;
    sqlite3_stmt* const s = owned.get();
    while (sqlite3_step(s) == SQLITE_ROW) {
      if (text(s, 1) == "ros2msg" && !text(s, 2).empty()) definitions_.emplace_back(text(s, 0), text(s, 2));
    }
  }

  std::string name_;
  DbHandle db_;
  StmtHandle messages_;
  std::vector<sqlite3_int64> topic_ids_;
  std::vector<TopicInfo> topics_;
  std::vector<std::pair<std::string, std::string>> definitions_;
};

}  // namespace

std::unique_ptr<Storage> open_db3_storage(const std::string& path) {
  return std::make_unique<Db3Storage>(path, nullptr, 0);
}

std::size_t count_db3_messages(const std::uint8_t* data, std::size_t size) {
  Db3Storage storage("<buffer>", data, size);
  cdr::MessageRegistry registry;
  storage.add_definitions(registry);
  std::size_t n = 0;
  while (storage.next()) ++n;
  return n;
}

}  // namespace perspecta::rosbag2
