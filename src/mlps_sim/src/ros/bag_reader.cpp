// scanBagRecords: the bag format 2.0 (http://wiki.ros.org/Bags/Format/2.0) read front to back.
// A record is <header_len u32><header: fields <len u32><name>=<value>><data_len u32><data>; the
// file is the version line, the bag header record (op 0x03, padded to 4 KB), then chunks (op
// 0x05, data: connection (0x07) and message (0x02) records) each followed by its index records
// (0x04), and at the end the connection and chunk info records (0x06) that rosbag opens by.
#include "mlps_sim/ros/bag_reader.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace mlps_sim {
namespace ros_conv {
namespace {

constexpr char kVersion[] = "#ROSBAG V2.0\n";
constexpr std::uint8_t kMessage = 0x02, kBagHeader = 0x03, kIndex = 0x04, kChunk = 0x05,
                       kChunkInfo = 0x06, kConnection = 0x07;

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // little-endian, as the format and every ROS platform
  return v;
}

using Fields = std::map<std::string, std::string>;

// The fields of a record header, or false when they do not parse.
bool parseFields(const std::uint8_t* p, std::uint32_t len, Fields& out) {
  out.clear();
  std::uint32_t i = 0;
  while (i < len) {
    if (len - i < 4) return false;
    const std::uint32_t fl = u32(p + i);
    i += 4;
    if (fl > len - i) return false;
    const std::string kv(reinterpret_cast<const char*>(p + i), fl);
    const auto eq = kv.find('=');
    if (eq == std::string::npos) return false;
    out[kv.substr(0, eq)] = kv.substr(eq + 1);
    i += fl;
  }
  return true;
}

struct Record {
  Fields header;
  std::uint64_t data = 0;  // offset of the data
  std::uint32_t data_len = 0;
  std::uint8_t op = 0;
  std::string cut;  // a chunk cut short: where (its complete records are still read)
};

// The record at `pos` within [pos, end) of buf; false when it is cut short or malformed. A chunk
// that was never closed (rosbag record killed) has data_len 0: it is taken to run to `end`.
bool readRecord(const std::vector<std::uint8_t>& buf, std::uint64_t pos, std::uint64_t end,
                Record& r, std::string& why) {
  why = "end of file inside a record at byte " + std::to_string(pos);
  if (end - pos < 4) return false;
  const std::uint32_t hl = u32(&buf[pos]);
  if (hl > end - pos - 4 || end - pos - 4 - hl < 4) return false;
  if (!parseFields(&buf[pos + 4], hl, r.header) || r.header["op"].size() != 1) {
    why = "malformed record header at byte " + std::to_string(pos);
    return false;
  }
  r.op = static_cast<std::uint8_t>(r.header["op"][0]);
  r.cut.clear();
  r.data = pos + 4 + hl + 4;
  r.data_len = u32(&buf[pos + 4 + hl]);
  if (r.op == kChunk && r.data_len == 0) r.data_len = static_cast<std::uint32_t>(end - r.data);
  if (r.data_len > end - r.data) {
    why = "end of file inside a " + std::string(r.op == kChunk ? "chunk" : "record") + " at byte " +
          std::to_string(end);
    if (r.op != kChunk) return false;
    r.cut = why;  // a chunk cut short still holds its complete records
    r.data_len = static_cast<std::uint32_t>(end - r.data);
  }
  return true;
}

class Scanner {
 public:
  Scanner(std::vector<std::uint8_t> buf, const BagRecordCallback& cb)
      : buf_(std::move(buf)), cb_(cb) {}

  BagScan run() {
    s_.file_size = buf_.size();
    std::uint64_t pos = std::strlen(kVersion);
    Record r;
    std::string why;
    while (pos < buf_.size()) {
      s_.bytes_read = pos;
      if (!readRecord(buf_, pos, buf_.size(), r, why)) return stopped(why);
      if (r.op == kIndex || r.op == kChunkInfo) {
        s_.reached_index = true;
        return stopped("reached the index at byte " + std::to_string(pos));
      }
      if (r.op == kChunk) {
        const std::string comp = r.header["compression"];
        if (comp != "none")
          return stopped("a " + comp + " compressed chunk at byte " + std::to_string(pos) +
                         " (rosbag decompress it)");
        if (!chunk(r.data, r.data + r.data_len, why)) return stopped(why);
        if (!r.cut.empty()) return stopped(r.cut);
      } else if (r.op == kConnection || r.op == kMessage) {
        if (!record(r)) return stopped("malformed record at byte " + std::to_string(pos));
      } else if (r.op != kBagHeader) {
        return stopped("unknown record op " + std::to_string(r.op) + " at byte " +
                       std::to_string(pos));
      }
      pos = r.data + r.data_len;
    }
    s_.bytes_read = buf_.size();
    return stopped("end of file after the last record");
  }

 private:
  BagScan stopped(const std::string& why) {
    s_.stop = why;
    return s_;
  }

  bool chunk(std::uint64_t pos, std::uint64_t end, std::string& why) {
    Record r;
    while (pos < end) {
      if (!readRecord(buf_, pos, end, r, why)) return false;
      if (!record(r)) {
        why = "malformed record at byte " + std::to_string(pos);
        return false;
      }
      pos = r.data + r.data_len;
      s_.bytes_read = pos;
    }
    return true;
  }

  // A connection or message record; false when its fields are not as the format says.
  bool record(Record& r) {
    const std::string& conn = r.header["conn"];
    if (conn.size() != 4) return false;
    const std::uint32_t id = u32(reinterpret_cast<const std::uint8_t*>(conn.data()));
    if (r.op == kConnection) {
      Fields f;
      if (!parseFields(&buf_[r.data], r.data_len, f)) return false;
      conns_[id] = BagConnection{r.header["topic"], f["type"], f["md5sum"]};
    } else if (r.op == kMessage) {
      const auto c = conns_.find(id);
      if (c == conns_.end()) return false;
      ++s_.messages;
      cb_(c->second, &buf_[r.data], r.data_len);
    }
    return true;
  }

  std::vector<std::uint8_t> buf_;
  const BagRecordCallback& cb_;
  std::map<std::uint32_t, BagConnection> conns_;
  BagScan s_;
};

}  // namespace

BagScan scanBagRecords(const std::string& file, const BagRecordCallback& on_message) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file + ": cannot open");
  std::vector<std::uint8_t> buf((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  const std::size_t n = std::strlen(kVersion);
  if (buf.size() < n || std::memcmp(buf.data(), kVersion, n) != 0)
    throw std::runtime_error(file + ": not a bag of format 2.0 (no '#ROSBAG V2.0' line)");
  return Scanner(std::move(buf), on_message).run();
}

std::string describeScan(const BagScan& s) {
  return "read " + std::to_string(s.messages) + " messages from " + std::to_string(s.bytes_read) +
         " of " + std::to_string(s.file_size) + " bytes (" + s.stop + ")";
}

}  // namespace ros_conv
}  // namespace mlps_sim
