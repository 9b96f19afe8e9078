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

  // What the pictures are drawn with: the parameters, bound in place (their defaults are
  // DrawingOptions').
  const DrawingOptions& options() const { return opt_; }

 private:
  std::vector<std::string> write_;
  DrawingOptions opt_;
  std::filesystem::path folder_;
};

}  // namespace perspecta::sinks
