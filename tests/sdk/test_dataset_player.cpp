// DatasetPlayer (roles/dataset_player.hpp): the players' common parameters and grab loop.
#include <filesystem>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/testing/harness.hpp"

using namespace perspecta;

namespace {

// A dataset of `size` 4x3 frames whose depth is (i + 1) metres at frame i.
class CountingPlayer : public DatasetPlayer {
 protected:
  void configure(Spec& s) override {
    s.describe("test player");
    s.param(size_, "size", "number of frames in the dataset", 5).range(0, 100);
    declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {500.0, 501.0, 2.0, 1.5});
    declare_player_params(s, "index of the first frame played", "stamp = frame index / fps");
  }
  std::size_t open_dataset(Context&) override { return std::size_t(size_); }
  std::shared_ptr<RgbdFrame> read_frame(Context&, std::size_t i, std::int64_t index) override {
    auto f = std::make_shared<RgbdFrame>();
    f->depth = DepthImage(4, 3, float(i + 1));
    f->intrinsics = intrinsics(4, 3);
    f->T_R_K = mount_T_R_K();
    f->stamp = double(index) / fps();
    return f;
  }

 private:
  int size_ = 5;
};

std::vector<std::shared_ptr<const RgbdFrame>> play(perspecta::testing::Harness& h) {
  h.open();
  std::vector<std::shared_ptr<const RgbdFrame>> frames;
  while (h.tick()) frames.push_back(h.output<RgbdFrame>("frame"));
  return frames;
}

// The names of the node's parameters in declaration order.
std::vector<std::string> param_names(const perspecta::testing::Harness& h) {
  std::vector<std::string> names;
  for (const auto& p : h.spec().params()) names.push_back(p.name());
  return names;
}

}  // namespace

TEST(DatasetPlayer, DeclaresTheCommonParametersInOrder) {
  perspecta::testing::Harness h(std::make_unique<CountingPlayer>());
  EXPECT_EQ(param_names(h), (std::vector<std::string>{"cloud_stride", "size", "intrinsics", "fps", "mount_height_m",
                                             "mount_tilt_deg", "mount_forward_m", "first_frame", "max_frames",
                                             "sequence"}));
  EXPECT_EQ(h.spec().find_param("fps")->doc(), "frame rate used for time stamps: stamp = frame index / fps");
  EXPECT_EQ(h.spec().find_param("first_frame")->doc(), "index of the first frame played");
  EXPECT_NE(h.spec().find_output("frame"), nullptr);
}

TEST(DatasetPlayer, PlaysFromFirstFrameForMaxFramesWithIndexAndSequence) {
  perspecta::testing::Harness h(std::make_unique<CountingPlayer>());
  h.param("first_frame", 1).param("max_frames", 3).param("sequence", 4).param("fps", 10.0);
  const auto frames = play(h);
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k]->index, std::int64_t(k));
    EXPECT_EQ(frames[k]->sequence, 4);
    EXPECT_EQ(frames[k]->depth.at(0, 0), float(k + 2)) << "frame " << k << " is dataset frame " << k + 1;
    EXPECT_DOUBLE_EQ(frames[k]->stamp, double(k) / 10.0);
  }
  EXPECT_DOUBLE_EQ(frames[0]->intrinsics.fy, 501.0);
  EXPECT_EQ(frames[0]->intrinsics.width, 4);
}

TEST(DatasetPlayer, EndsAtTheEndOfTheDataset) {
  perspecta::testing::Harness h(std::make_unique<CountingPlayer>());
  h.param("first_frame", 3);
  EXPECT_EQ(play(h).size(), 2u);   // frames 3 and 4 of 5
  perspecta::testing::Harness past(std::make_unique<CountingPlayer>());
  past.param("first_frame", 9);
  EXPECT_TRUE(play(past).empty());
}

TEST(DatasetPlayer, MountGivesTRK) {
  perspecta::testing::Harness h(std::make_unique<CountingPlayer>());
  h.param("mount_height_m", 0.575).param("mount_tilt_deg", 26.0).param("max_frames", 1);
  const auto frames = play(h);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0]->T_R_K.isApprox(camera_mount(0.575, deg2rad(26.0), 0.0)));
}

namespace {

// A reader of a "folder" of `frames` 2x2 frames whose depth is the frame's index; it keeps
// the options it was opened with, as the players' readers do.
struct ListOptions {
  int frames = 3;
  Intrinsics intrinsics{1.0, 1.0, 0.5, 0.5, 2, 2};
  Eigen::Isometry3d T_R_K = Eigen::Isometry3d::Identity();
};
struct ListReader {
  ListReader(std::filesystem::path folder, ListOptions o) : folder(std::move(folder)), options(o) {}
  std::size_t size() const { return std::size_t(options.frames); }
  std::shared_ptr<RgbdFrame> read(std::size_t i) const {
    auto f = std::make_shared<RgbdFrame>();
    f->depth = DepthImage(2, 2, float(i));
    f->intrinsics = options.intrinsics;
    f->T_R_K = options.T_R_K;
    return f;
  }
  std::filesystem::path folder;
  ListOptions options;
};

class ListPlayer : public FolderPlayer<ListReader, ListOptions> {
 protected:
  void configure(Spec& s) override {
    s.describe("test folder player");
    declare_folder(s, "the list's folder");
    s.param(options_.frames, "frames", "frames in the folder", ListOptions{}.frames).range(0, 100);
    declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {500.0, 501.0, 2.0, 1.5});
    declare_player_params(s, "index of the first frame played");
  }
};

}  // namespace

TEST(FolderPlayer, OpensTheReaderWithTheBoundOptionsIntrinsicsAndMount) {
  perspecta::testing::Harness h(std::make_unique<ListPlayer>());
  const std::filesystem::path folder = std::filesystem::temp_directory_path();
  h.param("folder", folder.string()).param("frames", 4).param("first_frame", 1).param("mount_height_m", 0.5);
  const auto frames = play(h);
  ASSERT_EQ(frames.size(), 3u);   // frames 1, 2, 3 of 4
  EXPECT_EQ(frames[0]->depth.at(0, 0), 1.0f);
  EXPECT_EQ(frames[2]->depth.at(0, 0), 3.0f);
  // The player's intrinsics parameter with the options' image size; the mount from mount_*.
  EXPECT_DOUBLE_EQ(frames[0]->intrinsics.fy, 501.0);
  EXPECT_EQ(frames[0]->intrinsics.width, 2);
  EXPECT_TRUE(frames[0]->T_R_K.isApprox(camera_mount(0.5, 0.0, 0.0)));
  EXPECT_EQ(static_cast<ListPlayer&>(h.node()).options().frames, 4);
}

TEST(FolderPlayer, FolderIsRequired) {
  perspecta::testing::Harness h(std::make_unique<ListPlayer>());
  EXPECT_TRUE(h.spec().find_param("folder")->is_required());
}

namespace {

// A live-like driver (no dataset): every grab() is a new 2x2 frame, for ever.
class EndlessDriver : public SensorDriver {
 protected:
  void configure(Spec& s) override {
    s.describe("test driver");
    declare_mount(s);
    declare_frame_count(s, "number of frames emitted (0 = unbounded)");
  }
  std::shared_ptr<const RgbdFrame> grab(Context&) override {
    if (frame_count_reached()) return nullptr;
    auto f = std::make_shared<RgbdFrame>();
    f->depth = DepthImage(2, 2, 1.0f);
    f->intrinsics = Intrinsics{1.0, 1.0, 0.5, 0.5, 2, 2};
    f->T_R_K = mount_T_R_K();
    number_frame(*f);
    return f;
  }
};

}  // namespace

TEST(SensorDriver, MountAndFrameCountAreTheRolesParameters) {
  perspecta::testing::Harness h(std::make_unique<EndlessDriver>());
  EXPECT_EQ(param_names(h), (std::vector<std::string>{"cloud_stride", "mount_height_m", "mount_tilt_deg", "mount_forward_m",
                                             "max_frames", "sequence"}));
  EXPECT_EQ(h.spec().find_param("max_frames")->doc(), "number of frames emitted (0 = unbounded)");
  h.param("max_frames", 4).param("sequence", 2).param("mount_tilt_deg", 10.0);
  const auto frames = play(h);
  ASSERT_EQ(frames.size(), 4u);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k]->index, std::int64_t(k));
    EXPECT_EQ(frames[k]->sequence, 2);
  }
  EXPECT_TRUE(frames[0]->T_R_K.isApprox(camera_mount(0.0, deg2rad(10.0), 0.0)));
  EXPECT_FALSE(h.tick()) << "the stream stays ended";
}
