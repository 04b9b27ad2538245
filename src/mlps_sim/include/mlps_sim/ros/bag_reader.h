// Reading recorded messages from bag files, for the trainer nodes (mlps_skills' trainer_node,
// mlps_hps' hps_trainer_node): every message of one type (or of one topic) of a bag, in the
// bag's order. A whole bag is read through rosbag's index (any compression). A bag rosbag cannot
// open - cut short (a full disk, an interrupted copy) or never closed (`rosbag record` killed
// before it wrote its index) - is read record by record instead, up to its first incomplete
// record, and the result says so and how far the file was read: such a bag trains on what it
// holds. (`rosbag reindex` recovers only whole chunks, and rosbag record writes one chunk per
// 768 KB: a bag of a few thousand transitions cut anywhere gives nothing back after a reindex.)
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace mlps_sim {
namespace ros_conv {

// A bag's connection record: what one topic carries.
struct BagConnection {
  std::string topic, type, md5sum;
};

// What scanBagRecords read.
struct BagScan {
  long messages = 0;  // complete message records passed on
  std::uint64_t bytes_read = 0, file_size = 0;
  bool reached_index = false;  // the scan ended at the bag's index: the data part was whole
  std::string stop;            // why the scan ended ("end of file inside a chunk at byte 51200")
};
// Reads a bag file (format 2.0, uncompressed chunks) record by record, without its index, and
// calls on_message for every complete message record with its connection and serialized bytes.
// Stops at the first record that is cut short or malformed, at a compressed chunk, or at the
// index. Throws std::runtime_error naming the file when it is not a bag of format 2.0.
using BagRecordCallback =
    std::function<void(const BagConnection&, const std::uint8_t* data, std::uint32_t size)>;
BagScan scanBagRecords(const std::string& file, const BagRecordCallback& on_message);
// "read N messages from 51200 of 76627 bytes (end of file inside a chunk at byte 51200)".
std::string describeScan(const BagScan& s);

// What readBagMessages read.
struct BagRead {
  long messages = 0;       // messages of the type (and topic) asked for, passed to on_msg
  bool truncated = false;  // rosbag could not open it: read by scanBagRecords, see note
  std::string note;        // for a truncated bag: rosbag's error and describeScan's line
};

// Every message of Msg's type in `file` (only those on `topic` when it is not empty), in the
// bag's order, to on_msg (whose exceptions pass through). Throws std::runtime_error naming the
// file when it is neither a bag rosbag opens nor one scanBagRecords can read.
template <class Msg>
BagRead readBagMessages(const std::string& file, const std::string& topic,
                        const std::function<void(const Msg&)>& on_msg) {
  const std::string type = ros::message_traits::DataType<Msg>::value();
  BagRead r;
  // Opened after construction, not by the constructor: a bag that fails to open half-way has
  // allocated its connection records, which only the destructor frees (a throwing constructor
  // runs none: LeakSanitizer caught it).
  auto bag = std::make_unique<rosbag::Bag>();
  std::string open_error;
  try {
    bag->open(file, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    open_error = e.what();
    bag.reset();
  }
  if (bag) {
    std::unique_ptr<rosbag::View> view;
    if (topic.empty())
      view = std::make_unique<rosbag::View>(*bag, rosbag::TypeQuery(type));
    else
      view = std::make_unique<rosbag::View>(*bag, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& mi : *view) {
      if (auto m = mi.instantiate<Msg>()) {
        on_msg(*m);
        ++r.messages;
      }
    }
    return r;
  }
  const std::string md5 = ros::message_traits::MD5Sum<Msg>::value();
  const BagScan s = scanBagRecords(
      file, [&](const BagConnection& c, const std::uint8_t* data, std::uint32_t size) {
        if (c.type != type || (!topic.empty() && c.topic != topic)) return;
        if (c.md5sum != md5 && c.md5sum != "*")
          throw std::runtime_error(file + ": " + c.topic + " holds " + type +
                                   " of another definition (md5 " + c.md5sum + ", this build's " +
                                   md5 + ")");
        Msg m;
        ros::serialization::IStream in(const_cast<std::uint8_t*>(data), size);
        ros::serialization::deserialize(in, m);
        on_msg(m);
        ++r.messages;
      });
  r.truncated = true;
  r.note = "rosbag cannot open it (" + open_error + "), " + describeScan(s);
  return r;
}

}  // namespace ros_conv
}  // namespace mlps_sim
