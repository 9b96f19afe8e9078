// sensor.icl_nuim: plays ICL-NUIM RGB-D frames with their ground-truth camera poses
// (node class; the export is in node.cpp).
#pragma once

#include <memory>

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/icl_nuim_reader.hpp"

namespace perspecta::sensors {

class IclNuimPlayer : public FolderPlayer<IclNuimReader, IclNuimOptions> {
 protected:
  void configure(Spec& s) override;
  // The reader's frame `i`, stamped i / fps (the dataset has no time stamps).
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;
};

}  // namespace perspecta::sensors
