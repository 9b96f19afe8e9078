#include "perspecta/rosbag2/bag_info.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "perspecta/mcap/summary_reader.hpp"
#include "perspecta/rosbag2/bag_reader.hpp"

namespace perspecta::rosbag2 {
namespace {

void note_time(BagInfo& info, std::uint64_t t) {
  if (info.message_count == 0 || t < info.start_ns) info.start_ns = t;
  if (info.message_count == 0 || t > info.end_ns) info.end_ns = t;
}

// Counts of one MCAP file from its Statistics record; false when it has none.
bool add_mcap_statistics(const std::string& file, BagInfo& info) {
  const auto summary = mcap::read_summary(file);
  if (!summary || !summary->statistics) return false;
  const auto& st = *summary->statistics;
  for (const auto& [channel, count] : st.channel_message_counts) {
    const auto c = summary->channels.find(channel);
    if (c == summary->channels.end()) return false;  // counts we cannot attribute: scan instead
    for (auto& t : info.topics) {
      if (t.name == c->second.topic) t.message_count += count;
    }
  }
  if (st.message_count > 0) {
    if (info.message_count == 0 || st.message_start_time < info.start_ns) info.start_ns = st.message_start_time;
    if (info.message_count == 0 || st.message_end_time > info.end_ns) info.end_ns = st.message_end_time;
    info.message_count += st.message_count;
  }
  return true;
}

// Exact: a double cannot hold nanoseconds since the epoch.
std::string seconds(std::uint64_t ns) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%llu.%09llu", static_cast<unsigned long long>(ns / 1000000000u),
                static_cast<unsigned long long>(ns % 1000000000u));
  return buf;
}

}  // namespace

BagInfo bag_info(const std::string& path) {
  BagReader reader(path);
  BagInfo info;
  info.files = reader.files();
  info.storage_identifier = reader.storage_identifier();
  info.topics = reader.topics();
  for (auto& t : info.topics) {
    t.message_count = 0;
    if (!reader.has_definition(t.type)) info.unknown_types.push_back(t.type);
  }
  bool all_from_statistics = true;
  for (const auto& f : info.files) {
    if (std::filesystem::path(f).extension() != ".mcap" || !add_mcap_statistics(f, info)) all_from_statistics = false;
  }
  if (!all_from_statistics) {  // scan every message instead
    info.message_count = 0;
    info.start_ns = info.end_ns = 0;
    for (auto& t : info.topics) t.message_count = 0;
    while (auto m = reader.next()) {
      note_time(info, m->log_time);
      ++info.message_count;
      ++info.topics.at(m->topic).message_count;
    }
  }
  return info;
}

std::string format_bag_info(const BagInfo& info) {
  std::ostringstream out;
  out << "Files:             ";
  for (std::size_t i = 0; i < info.files.size(); ++i) out << (i ? "\n                   " : "") << info.files[i];
  out << "\nStorage id:        " << info.storage_identifier << "\n";
  const std::uint64_t duration = info.message_count ? info.end_ns - info.start_ns : 0;
  out << "Duration:          " << seconds(duration) << "s\n";
  out << "Start:             " << seconds(info.start_ns) << " (ns " << info.start_ns << ")\n";
  out << "End:               " << seconds(info.end_ns) << " (ns " << info.end_ns << ")\n";
  out << "Messages:          " << info.message_count << "\n";
  out << "Topic information: ";
  for (std::size_t i = 0; i < info.topics.size(); ++i) {
    const auto& t = info.topics[i];
    out << (i ? "                   " : "") << "Topic: " << t.name << " | Type: " << t.type << " | Count: "
        << t.message_count << " | Serialization Format: " << t.serialization_format << "\n";
  }
  if (info.topics.empty()) out << "\n";
  for (const auto& u : info.unknown_types) {
    out << "Unknown type:      " << u << " (no message definition in the bag and none built in: listed, not decodable)\n";
  }
  return out.str();
}

}  // namespace perspecta::rosbag2
