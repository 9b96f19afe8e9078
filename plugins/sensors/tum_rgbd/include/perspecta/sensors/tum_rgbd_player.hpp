// sensor.tum_rgbd: plays a TUM RGB-D benchmark folder as RGB-D frames (node class;
// the plugin export is in node.cpp so that tests can drive the class directly).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/tum_rgbd_reader.hpp"

namespace perspecta::sensors {

class TumRgbdPlayer : public DatasetPlayer {
 public:
  // The options the reader runs with (the player adds its intrinsics and mount): what the parameters bound.
  const TumRgbdOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string folder_;
  TumRgbdOptions options_;   // the parameters, bound in place (defaults: the struct's)
  std::optional<TumRgbdReader> reader_;
};

}  // namespace perspecta::sensors
