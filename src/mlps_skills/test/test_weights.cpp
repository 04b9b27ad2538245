#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "mlps_skills/artifacts/weights.h"

namespace mlps_skills {
namespace {

std::string tempPath(const std::string& name) {
  return "/tmp/mlps_skills_test_" + std::to_string(::getpid()) + "_" + name;
}

WeightFile sample() {
  WeightFile w;
  w.set("actor.trunk.0.weight", {3, 2}, {1, 2, 3, 4, 5, 6});
  w.set("actor.trunk.0.bias", {3}, {-1, 0, 1});
  w.set("encoder.scale", {}, {0.5f});
  return w;
}

std::string readAll(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void writeAll(const std::string& p, const std::string& s) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << s;
}

template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const WeightFileError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(WeightFile, RoundTripKeepsNamesShapesAndBits) {
  const auto path = tempPath("rt.bin");
  const auto w = sample();
  w.save(path);
  const auto r = WeightFile::load(path);
  EXPECT_TRUE(r == w);
  EXPECT_EQ(r.get("actor.trunk.0.weight").shape, (std::vector<int64_t>{3, 2}));
  EXPECT_EQ(r.get("actor.trunk.0.weight").data[5], 6.0f);
  EXPECT_EQ(r.get("encoder.scale").numel(), 1);
  EXPECT_EQ(r.names("actor."),
            (std::vector<std::string>{"actor.trunk.0.bias", "actor.trunk.0.weight"}));
  std::remove(path.c_str());
}

TEST(WeightFile, SaveLeavesNoTemporaryFiles) {
  const auto path = tempPath("clean.bin");
  sample().save(path);
  sample().save(path);  // replacing an existing file
  const std::string stem = std::filesystem::path(path).filename().string() + ".tmp";
  for (const auto& e : std::filesystem::directory_iterator("/tmp"))
    EXPECT_EQ(e.path().filename().string().rfind(stem, 0), std::string::npos) << e.path();
  EXPECT_TRUE(WeightFile::load(path) == sample());
  std::remove(path.c_str());
}

TEST(WeightFile, SetRejectsDataThatDoesNotFitTheShape) {
  WeightFile w;
  EXPECT_NE(errorOf([&] {
              w.set("a", {2, 2}, std::vector<float>{1, 2, 3});
            }).find("needs 4 values, got 3"),
            std::string::npos);
  EXPECT_THROW(w.set("", {1}, std::vector<float>{1}), WeightFileError);
}

TEST(WeightFile, GetNamesMissingTensorAndWrongShape) {
  const auto w = sample();
  const auto missing = errorOf([&] { w.get("actor.mean.weight"); });
  EXPECT_NE(missing.find("'actor.mean.weight' is missing"), std::string::npos) << missing;
  EXPECT_NE(missing.find("actor.trunk.0.bias"), std::string::npos) << missing;
  const auto shape = errorOf([&] { w.get("actor.trunk.0.weight", {2, 3}); });
  EXPECT_NE(shape.find("[3, 2], expected [2, 3]"), std::string::npos) << shape;
}

TEST(WeightFile, LoadReportsMissingFile) {
  const auto e = errorOf([] { WeightFile::load("/nonexistent/weights.bin"); });
  EXPECT_NE(e.find("cannot open '/nonexistent/weights.bin'"), std::string::npos) << e;
}

TEST(WeightFile, LoadReportsTruncation) {
  const auto path = tempPath("trunc.bin");
  sample().save(path);
  const auto bytes = readAll(path);
  for (size_t keep : {size_t(0), size_t(10), bytes.size() / 2, bytes.size() - 1}) {
    writeAll(path, bytes.substr(0, keep));
    const auto e = errorOf([&] { WeightFile::load(path); });
    EXPECT_NE(e.find("truncated"), std::string::npos) << "kept " << keep << ": " << e;
  }
  std::remove(path.c_str());
}

TEST(WeightFile, LoadReportsChecksumMismatchOnAnyFlippedDataByte) {
  const auto path = tempPath("flip.bin");
  sample().save(path);
  const auto bytes = readAll(path);
  for (size_t pos = 24; pos + 8 < bytes.size(); pos += 7) {  // past magic/version/size
    auto bad = bytes;
    bad[pos] ^= 0x10;
    writeAll(path, bad);
    const auto e = errorOf([&] { WeightFile::load(path); });
    EXPECT_NE(e.find("checksum mismatch"), std::string::npos) << "byte " << pos << ": " << e;
  }
  std::remove(path.c_str());
}

TEST(WeightFile, LoadReportsBadMagicVersionAndTrailingBytes) {
  const auto path = tempPath("hdr.bin");
  sample().save(path);
  auto bytes = readAll(path);
  auto bad = bytes;
  bad[0] = 'X';
  writeAll(path, bad);
  EXPECT_NE(errorOf([&] { WeightFile::load(path); }).find("bad magic"), std::string::npos);
  bad = bytes;
  bad[8] = 9;
  writeAll(path, bad);
  EXPECT_NE(errorOf([&] { WeightFile::load(path); }).find("version 9 is not supported"),
            std::string::npos);
  writeAll(path, bytes + "xx");
  EXPECT_NE(errorOf([&] { WeightFile::load(path); }).find("2 trailing bytes"), std::string::npos);
  std::remove(path.c_str());
}

TEST(WeightFile, SubsetKeepsOnlyThePrefix) {
  const auto s = sample().subset("encoder.");
  EXPECT_EQ(s.size(), 1u);
  EXPECT_TRUE(s.has("encoder.scale"));
}

}  // namespace
}  // namespace mlps_skills
