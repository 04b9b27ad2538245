// readBagMessages on whole bags and on bags rosbag cannot open (cut short), as the trainer
// nodes read them: a cut bag gives back its complete messages, in order, and says so.
#include <gtest/gtest.h>
#include <mlps_msgs/Transition.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "mlps_sim/ros/bag_reader.h"

namespace mlps_sim {
namespace {

namespace fs = std::filesystem;
using ros_conv::readBagMessages;

class BagReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mlps_bag_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // n Transitions (step = index, 20 obs entries) on /sim/transition, one String on /other.
  std::string writeBag(int n, rosbag::CompressionType comp = rosbag::compression::Uncompressed) {
    const std::string file = (dir_ / "full.bag").string();
    rosbag::Bag bag(file, rosbag::bagmode::Write);
    bag.setCompression(comp);
    std_msgs::String other;
    other.data = "not a transition";
    bag.write("/other", ros::Time(1.0), other);
    for (int i = 0; i < n; ++i) {
      mlps_msgs::Transition t;
      t.step = static_cast<std::uint32_t>(i);
      t.obs.assign(20, 0.5 * i);
      bag.write("/sim/transition", ros::Time(1.0 + 0.01 * i), t);
    }
    bag.close();
    return file;
  }

  // The first `bytes` bytes of `file` as a bag of its own.
  std::string cut(const std::string& file, std::uintmax_t bytes) {
    const std::string out = (dir_ / ("cut" + std::to_string(bytes) + ".bag")).string();
    std::ifstream in(file, std::ios::binary);
    std::vector<char> buf(bytes);
    in.read(buf.data(), static_cast<std::streamsize>(bytes));
    std::ofstream(out, std::ios::binary).write(buf.data(), static_cast<std::streamsize>(bytes));
    return out;
  }

  // The steps read from `file` (topic: "" = every Transition).
  std::vector<std::uint32_t> steps(const std::string& file, ros_conv::BagRead& r,
                                   const std::string& topic = "") {
    std::vector<std::uint32_t> out;
    r = readBagMessages<mlps_msgs::Transition>(
        file, topic, [&](const mlps_msgs::Transition& t) { out.push_back(t.step); });
    return out;
  }

  fs::path dir_;
};

TEST_F(BagReaderTest, AWholeBagIsReadThroughItsIndex) {
  ros_conv::BagRead r;
  const auto s = steps(writeBag(300), r);
  EXPECT_FALSE(r.truncated) << r.note;
  EXPECT_EQ(r.messages, 300);
  ASSERT_EQ(s.size(), 300u);
  for (std::uint32_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i], i);
  EXPECT_EQ(steps(writeBag(300), r, "/other").size(), 0u);  // only Transitions, by type
}

TEST_F(BagReaderTest, ABagCutShortGivesBackItsCompleteMessagesInOrderAndSaysSo) {
  const std::string full = writeBag(300);
  const auto size = fs::file_size(full);
  ros_conv::BagRead r;
  const auto s = steps(cut(full, size * 6 / 10), r);
  EXPECT_TRUE(r.truncated);
  ASSERT_GT(s.size(), 100u);  // ~60 % of the message bytes
  EXPECT_LT(s.size(), 300u);
  EXPECT_EQ(r.messages, static_cast<long>(s.size()));
  for (std::uint32_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i], i);
  EXPECT_NE(r.note.find("rosbag cannot open it"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("of " + std::to_string(size * 6 / 10) + " bytes"), std::string::npos)
      << r.note;
  EXPECT_NE(r.note.find("end of file inside"), std::string::npos) << r.note;
  // With a topic: the same messages (the String on /other is not one of them).
  EXPECT_EQ(steps(cut(full, size * 6 / 10), r, "/sim/transition"), s);
}

TEST_F(BagReaderTest, ABagCutInsideItsIndexStillHoldsEveryMessage) {
  const std::string full = writeBag(300);
  ros_conv::BagRead r;
  const auto s = steps(cut(full, fs::file_size(full) - 100), r);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(s.size(), 300u);
  EXPECT_NE(r.note.find("reached the index"), std::string::npos) << r.note;
}

TEST_F(BagReaderTest, ACompressedBagCutShortAndAFileThatIsNoBagAreNamed) {
  const std::string full = writeBag(300, rosbag::compression::BZ2);
  ros_conv::BagRead r;
  EXPECT_EQ(steps(cut(full, fs::file_size(full) / 2), r).size(), 0u);
  EXPECT_TRUE(r.truncated);
  EXPECT_NE(r.note.find("bz2 compressed chunk"), std::string::npos) << r.note;
  const std::string junk = (dir_ / "junk.bag").string();
  std::ofstream(junk) << "not a bag\n";
  try {
    steps(junk, r);
    ADD_FAILURE() << "expected an error for " << junk;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a bag"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mlps_sim
