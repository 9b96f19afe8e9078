// sensor.tum_rgbd: plays a TUM RGB-D benchmark folder as RGB-D frames (node class;
// the plugin export is in node.cpp so that tests can drive the class directly).
#pragma once

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/tum_rgbd_reader.hpp"

namespace perspecta::sensors {

class TumRgbdPlayer : public FolderPlayer<TumRgbdReader, TumRgbdOptions> {
 protected:
  void configure(Spec& s) override;
};

}  // namespace perspecta::sensors
