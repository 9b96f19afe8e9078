// Role: sensor (roles/sensor_driver.hpp), for drivers that play a recorded dataset frame by
// frame. The parameters every player shares (camera mount and frame count from the sensor
// role, first_frame, optionally fps and intrinsics) and the grab loop live here; a player
// opens its dataset and reads one frame:
//
//   void configure(Spec& s) override {          // the player's own parameters, then
//     declare_intrinsics(s, "[fx, fy, cx, cy] (pixels)", {525.0, 525.0, 319.5, 239.5});
//     declare_player_params(s, "index of the first frame played", "stamp = frame index / fps");
//   }
//   std::size_t open_dataset(Context&) override;   // returns the number of frames
//   std::shared_ptr<RgbdFrame> read_frame(Context&, std::size_t i, std::int64_t index) override;
//
// A player of a folder that a reader class reads frame by frame derives from FolderPlayer
// (below), which opens the reader and reads its frames; the player declares its parameters.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/roles/sensor_driver.hpp"

namespace perspecta {

class DatasetPlayer : public SensorDriver {
 public:
  // Opens the dataset (parameters are bound), then plays from first_frame (a stream ended
  // before starts again).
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
  double fps() const { return fps_; }

 private:
  std::shared_ptr<const RgbdFrame> grab(Context& c) final;

  std::vector<double> intrinsics_;
  double fps_ = 30.0;
  int first_frame_ = 0;
  std::size_t frames_ = 0, next_ = 0;
};

// A DatasetPlayer of a folder read by `Reader`: `Reader(std::filesystem::path folder, Options)`
// with `size()` (frames) and `read(i)` (a std::shared_ptr<RgbdFrame>). `Options` are the
// reader's parameters, bound in place by the player's configure (each default is the
// struct's); at open the player sets their `intrinsics` from its `intrinsics` parameter (the
// options' width and height kept) and `T_R_K` from the mount_* parameters. configure declares
// `folder` with declare_folder, declare_intrinsics and, last, declare_player_params.
template <class Reader, class Options>
class FolderPlayer : public DatasetPlayer {
 public:
  // The options the reader runs with (the player adds its intrinsics and mount): what the parameters bound.
  const Options& options() const { return options_; }

 protected:
  // Declares `folder`, the dataset's folder (required).
  ParamSpec& declare_folder(Spec& s, std::string doc) {
    return s.param(folder_, "folder", std::move(doc), "").required().input_dir();
  }

  std::size_t open_dataset(Context&) override {
    Options o = options_;
    o.intrinsics = intrinsics(o.intrinsics.width, o.intrinsics.height);
    o.T_R_K = mount_T_R_K();
    reader_.emplace(folder_, o);
    return reader_->size();
  }
  // Frame `i` as the reader reads it.
  std::shared_ptr<RgbdFrame> read_frame(Context&, std::size_t i, std::int64_t) override { return reader_->read(i); }

  // The reader's parameters, for configure to bind in place.
  Options options_;

 private:
  std::string folder_;
  std::optional<Reader> reader_;
};

}  // namespace perspecta
