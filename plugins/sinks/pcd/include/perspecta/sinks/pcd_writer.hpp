// Writing perspecta::PointCloud as PCD (binary or binary_compressed, through PCL).
#pragma once

#include <filesystem>
#include <string>

#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/roles/sink.hpp"

namespace perspecta::sinks {

enum class PcdCoordinates { body, optical };

// Writes fields x y z (and rgb when the cloud has colours), keeping an organized
// cloud's width x height and its NaN points. `optical` converts body-frame points
// (x forward, y left, z up) into the camera optical frame (x right, y down, z forward),
// which is what PCL's tools and sensor.pcd_player expect of a camera cloud.
// Throws InvalidInput naming the file when it cannot be written.
void write_pcd(const std::filesystem::path& file, const PointCloud& cloud, bool compressed, PcdCoordinates coordinates);

// sink.pcd: one PCD file per input and tick: <port>_<tick, 6 digits>.pcd.
class PcdSink : public Sink {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  std::string coordinates_;
  bool compressed_{};
  std::filesystem::path folder_;
};

}  // namespace perspecta::sinks
