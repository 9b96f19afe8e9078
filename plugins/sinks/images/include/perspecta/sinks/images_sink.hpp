// sink.images: PNG pictures per tick (node class; the export is in node.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/roles/sink.hpp"
#include "perspecta/sinks/scene_drawing.hpp"

namespace perspecta::sinks {

class ImagesSink : public Sink {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

 private:
  std::vector<std::string> write_;
  DrawingOptions opt_;
  std::filesystem::path folder_;
};

}  // namespace perspecta::sinks
