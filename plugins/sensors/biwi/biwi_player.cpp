#include "perspecta/sensors/biwi_player.hpp"

#include "perspecta/errors.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::sensors {
namespace fs = std::filesystem;

void BiwiPlayer::configure(Spec& s) {
  s.describe(
      "Plays Biwi Kinect Head Pose frames (frame_NNNNN_depth.bin, compressed depth in mm) as depth-only "
      "RGB-D frames in metres, and their ground-truth head pose (frame_NNNNN_pose.bin) on `truth`: head "
      "centre in K (metres), nose-tip frame H with x along the gaze.");
  s.output<HeadPoses>("truth", "the released head pose of the frame (only when its _pose.bin exists)");
  s.param(path_, "path", "a folder of Biwi frames or one frame_NNNNN_depth.bin", "").required().input_path();
  BiwiPlayerOptions& o = options_;
  const BiwiPlayerOptions d;
  s.param(o.calibration, "calibration", "depth.cal to use (default: depth.cal beside the frames, else `intrinsics`)",
          d.calibration)
      .input_file();
  declare_intrinsics(s, "[fx, fy, cx, cy] when there is no depth.cal (pixels)", {575.816, 575.816, 320.0, 240.0});
  s.param(o.nose_offset_H, "nose_offset_H_m",
          "nose tip relative to the released head centre in head axes [gaze, left, up] (m); the default is "
          "measured on the released frames (docs/readers_and_sinks.md)",
          d.nose_offset_H)
      .range(-0.3, 0.3);
  declare_player_params(s, "position (in sorted order) of the first frame played", "stamp = frame number / fps");
}

std::size_t BiwiPlayer::open_dataset(Context&) {
  frames_ = list_biwi_frames(path_);
  std::error_code ec;
  const fs::path folder = fs::is_directory(path_, ec) ? fs::path(path_) : fs::path(path_).parent_path();
  const std::string& calibration = options_.calibration;
  fs::path cal = calibration.empty() ? folder / "depth.cal" : fs::path(calibration);
  if (!calibration.empty() || fs::exists(cal, ec)) {
    K_ = read_biwi_calibration(cal);
    calibration_used_ = cal.string();
  } else {
    K_ = intrinsics(640, 480);
    calibration_used_.clear();
  }
  T_R_K_ = mount_T_R_K();
  return frames_.size();
}

std::shared_ptr<RgbdFrame> BiwiPlayer::read_frame(Context& c, std::size_t i, std::int64_t index) {
  const BiwiFrameFiles& files = frames_[i];
  auto f = std::make_shared<RgbdFrame>();
  f->stamp = files.number / fps();
  f->depth = biwi_depth_to_metres(read_biwi_depth_mm(files.depth));
  f->intrinsics = K_;
  if (calibration_used_.empty()) {
    f->intrinsics.width = f->depth.width;
    f->intrinsics.height = f->depth.height;
  } else if (f->intrinsics.width != f->depth.width || f->intrinsics.height != f->depth.height) {
    throw InvalidInput(files.depth.string() + ": depth is " + std::to_string(f->depth.width) + "x" +
                       std::to_string(f->depth.height) + " but " + calibration_used_ + " says " +
                       std::to_string(K_.width) + "x" + std::to_string(K_.height));
  }
  f->T_R_K = T_R_K_;
  f->source = files.depth.string();
  if (files.pose) {
    HeadPoses truth;
    truth.index = index;
    truth.T_R_K = T_R_K_;
    truth.heads.push_back(biwi_head_pose(read_biwi_pose(*files.pose), options_.nose_offset_H, 0));
    c.emit("truth", std::move(truth));
  }
  return f;
}

}  // namespace perspecta::sensors
