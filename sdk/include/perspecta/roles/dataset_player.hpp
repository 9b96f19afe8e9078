// Role: sensor (roles/sensor_driver.hpp), for drivers that play a recorded dataset frame by
// frame. The parameters every player shares (camera mount, first_frame, max_frames,
// sequence, optionally fps and intrinsics) and the grab loop live here; a player opens its
// dataset and reads one frame:
//
//   void configure(Spec& s) override {          // the player's own parameters, then
//     declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {525.0, 525.0, 319.5, 239.5});
//     declare_player_params(s, "index of the first frame played", "stamp = frame index / fps");
//   }
//   std::size_t open_dataset(Context&) override;   // returns the number of frames
//   std::shared_ptr<RgbdFrame> read_frame(Context&, std::size_t i, std::int64_t index) override;
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/roles/sensor_driver.hpp"

namespace perspecta {

class DatasetPlayer : public SensorDriver {
 public:
  // Opens the dataset (parameters are bound), then plays from first_frame.
  void open(Context& c) final;

 protected:
  // Opens the dataset; returns its number of frames. Throw InvalidInput naming the file for bad data.
  virtual std::size_t open_dataset(Context& c) = 0;
  // Reads frame `i` of the dataset (first_frame <= i < the number of frames), the `index`-th
  // frame played (0, 1, ...). The frame's index and sequence are set afterwards. May emit
  // extra outputs (e.g. ground truth).
  virtual std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) = 0;

  // Declares `intrinsics`, [fx, fy, cx, cy] in pixels (4 values, each in [0, 1e5]).
  ParamSpec& declare_intrinsics(Spec& s, std::string doc, std::vector<double> def);
  // Declares, in this order (call it last in configure): fps (only when `stamp_rule` is
  // given: "frame rate used for time stamps: <stamp_rule>"), mount_height_m, mount_tilt_deg,
  // mount_forward_m, first_frame (documented by `first_frame_doc`), max_frames, sequence.
  void declare_player_params(Spec& s, std::string first_frame_doc, std::string stamp_rule = {});

  // `intrinsics` of an image of width x height pixels.
  Intrinsics intrinsics(int width, int height) const;
  // T_R_K of the camera mount (geometry.hpp camera_mount, from the mount_* parameters).
  Eigen::Isometry3d mount_T_R_K() const;
  double fps() const { return fps_; }

 private:
  std::shared_ptr<const RgbdFrame> grab(Context& c) final;

  std::vector<double> intrinsics_;
  double fps_ = 30.0;
  double mount_height_m_ = 0, mount_tilt_deg_ = 0, mount_forward_m_ = 0;
  int first_frame_ = 0, max_frames_ = 0, sequence_ = 0;
  std::size_t frames_ = 0, next_ = 0;
  std::int64_t played_ = 0;
};

}  // namespace perspecta
