// OpenCV contrib's CSRT and KCF trackers as baselines for the tracker role.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perspecta/image.hpp"
#include "perspecta/messages/tracking.hpp"
#include "perspecta/roles/tracker.hpp"

namespace perspecta::tracking {

enum class OpenCvTrackerKind { csrt, kcf };

// cv::TrackerKCF::Params, with OpenCV 4's defaults (a test compares them with OpenCV's own).
struct KcfSettings {
  double detect_thresh = 0.5;             // peak response below this: the target is lost
  double sigma = 0.2;                     // Gaussian kernel bandwidth
  double lambda = 0.0001;                 // regularisation
  double interp_factor = 0.075;           // model adaptation rate per frame
  double output_sigma_factor = 0.0625;    // label bandwidth relative to the target size (1/16)
  double pca_learning_rate = 0.15;        // compression learning rate
  bool resize = true;                     // shrink large targets to max_patch_size pixels
  int max_patch_size = 6400;              // 80 x 80
  bool split_coeff = true;
  bool wrap_kernel = false;
  bool compress_feature = true;           // PCA-compress `compressed_features`
  int compressed_size = 2;                // feature size after compression
  std::vector<std::string> features = {"gray"};            // desc_npca: used as they are
  std::vector<std::string> compressed_features = {"cn"};   // desc_pca: compressed (gray, cn)
};

// cv::TrackerCSRT::Params (the main ones), with OpenCV 4's defaults.
struct CsrtSettings {
  bool use_hog = true, use_color_names = true, use_gray = true, use_rgb = false;
  bool use_channel_weights = true, use_segmentation = true;
  std::string window_function = "hann";   // hann, cheb, kaiser
  double kaiser_alpha = 3.75, cheb_attenuation = 45;
  double padding = 3.0;                   // search area relative to the target
  double template_size = 200;
  double gsl_sigma = 1.0;
  double filter_lr = 0.02, weights_lr = 0.02;   // learning rates of the filter and channel weights
  int admm_iterations = 4;
  int histogram_bins = 16;
  double histogram_lr = 0.04;
  int background_ratio = 2;
  int number_of_scales = 33;
  double scale_step = 1.02, scale_lr = 0.025, scale_sigma_factor = 0.25;
  double psr_threshold = 0.035;           // peak-to-sidelobe ratio below this: the target is lost
};

struct OpenCvTrackerSettings {
  KcfSettings kcf;
  CsrtSettings csrt;
};

// OpenCV's own defaults, read from a default cv::TrackerKCF::Params / cv::TrackerCSRT::Params.
KcfSettings opencv_kcf_defaults();
CsrtSettings opencv_csrt_defaults();
// The fields in which two settings differ, compared as OpenCV stores them (float).
std::vector<std::string> differences(const KcfSettings& a, const KcfSettings& b);
std::vector<std::string> differences(const CsrtSettings& a, const CsrtSettings& b);
// The problem with a combination of settings OpenCV cannot run (no feature selected, a
// compressed size above the compressed features' channels), or "".
std::string check_settings(OpenCvTrackerKind kind, const OpenCvTrackerSettings& s);

struct OpenCvTrackState {
  Rect box;
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // the click point, carried with the box (scaled with it)
  bool valid = false;                                // the OpenCV tracker reported success
  double depth_m = 0;                                // median depth at the point (0 if none)
};

// Plain wrapper (OpenCV stays out of this header). Colour only; depth gives depth_m.
class OpenCvTracker {
 public:
  explicit OpenCvTracker(OpenCvTrackerKind kind, OpenCvTrackerSettings settings = {});
  ~OpenCvTracker();
  OpenCvTracker(OpenCvTracker&&) noexcept;
  OpenCvTracker& operator=(OpenCvTracker&&) noexcept;

  void initialise(const ColorImage& rgb, const DepthImage& depth, const Rect& box, const Eigen::Vector2d& point);
  const OpenCvTrackState& update(const ColorImage& rgb, const DepthImage& depth);
  const OpenCvTrackState& state() const { return state_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OpenCvTrackState state_;
  Eigen::Vector2d offset_rel_ = Eigen::Vector2d::Zero();   // click point relative to the box, in box sizes
};

// tracker.opencv: `algorithm: csrt | kcf`, and OpenCV's settings of each (kcf_*, csrt_*).
class OpenCvTrackerNode final : public Tracker {
 public:
  void initialise(const RgbdFrame& frame, const Rect& box, const Eigen::Vector2d& point) override;
  ObjectTrack update(const RgbdFrame& frame) override;

  // Which tracker runs and with what: the parameters, bound in place (the settings' defaults
  // are the structs', OpenCV's own; the algorithm's is its declaration).
  OpenCvTrackerKind algorithm() const { return algorithm_; }
  const OpenCvTrackerSettings& options() const { return settings_; }

 protected:
  void configure(Spec& s) override;
  void open(Context& c) override;

 private:
  OpenCvTrackerKind algorithm_{};
  OpenCvTrackerSettings settings_;
  std::unique_ptr<OpenCvTracker> tracker_;
};

}  // namespace perspecta::tracking
