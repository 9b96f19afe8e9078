// sensor.icl_nuim: plays ICL-NUIM RGB-D frames with their ground-truth camera poses
// (node class; the export is in node.cpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perspecta/roles/dataset_player.hpp"
#include "perspecta/sensors/icl_nuim_reader.hpp"

namespace perspecta::sensors {

class IclNuimPlayer : public DatasetPlayer {
 public:
  // The options the reader runs with (the player adds its intrinsics and mount): what the parameters bound.
  const IclNuimOptions& options() const { return options_; }

 protected:
  void configure(Spec& s) override;
  std::size_t open_dataset(Context& c) override;
  std::shared_ptr<RgbdFrame> read_frame(Context& c, std::size_t i, std::int64_t index) override;

 private:
  std::string folder_;
  IclNuimOptions options_;   // the parameters, bound in place (defaults: the struct's)
  std::optional<IclNuimReader> reader_;
};

}  // namespace perspecta::sensors
