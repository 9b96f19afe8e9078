#include "perspecta/sensors/openni2_driver.hpp"

namespace perspecta::sensors {

void OpenNI2Driver::configure(Spec& s) {
  s.describe(
      "Depth (and registered colour) from an OpenNI2 device (Kinect, Xtion) or an .oni recording. Recordings "
      "are read frame by frame (manual playback speed: no frame is dropped) and end the stream after their "
      "last frame; a live device streams until max_frames.");
  OpenNI2Options& o = options_;
  const OpenNI2Options d;
  s.param(o.uri, "uri", "device URI (empty = the first device found)", d.uri);
  s.param(o.oni_file, "oni_file", "an .oni recording to play instead of a device", d.oni_file).input_file();
  s.param(o.color, "color", "open the colour stream as well", d.color);
  s.param(o.registration, "registration", "register depth to colour when the device supports it", d.registration);
  s.param(resolution_, "resolution", "[width, height] of the live depth and colour modes",
          std::vector<double>{double(d.width), double(d.height)})
      .size(2)
      .range(1, 4096);
  s.param(o.fps, "fps", "frame rate of the live modes", d.fps).range(1, 240);
  s.param(o.timeout_ms, "timeout_ms", "longest wait for a frame (ms) before failing", d.timeout_ms).range(1, 600000);
  s.param(o.intrinsics, "intrinsics", "[fx, fy, cx, cy] (pixels); empty = from the stream's field of view",
          d.intrinsics)
      .range(0, 1e5);
  declare_mount(s);
  declare_frame_count(s, "number of frames emitted (0 = all of a recording, unbounded live)");
}

void OpenNI2Driver::open(Context&) {
  OpenNI2Options o = options_;
  o.width = int(resolution_[0]);
  o.height = int(resolution_[1]);
  o.T_R_K = mount_T_R_K();
  camera_.open(o);
  restart_stream();
}

std::shared_ptr<const RgbdFrame> OpenNI2Driver::grab(Context&) {
  if (frame_count_reached()) return nullptr;
  auto f = camera_.grab();
  if (!f) return nullptr;
  number_frame(*f);
  return f;
}

void OpenNI2Driver::close() { camera_.close(); }

}  // namespace perspecta::sensors
