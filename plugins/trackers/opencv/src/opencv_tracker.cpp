#include "perspecta/tracking/opencv_tracker.hpp"

#include <cmath>
#include <type_traits>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/tracking/depth_weight_mask.hpp"

namespace perspecta::tracking {

struct OpenCvTracker::Impl {
  OpenCvTrackerKind kind;
  OpenCvTrackerSettings settings;
  cv::Ptr<cv::Tracker> tracker;
  int width = 0, height = 0;
};

namespace {
// A read-only view of the colour image (no copy).
cv::Mat view(const ColorImage& rgb) {
  return cv::Mat(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.data.data()));
}
std::string rect_text(const Rect& r) {
  std::ostringstream s;
  s << "[" << r.x << ", " << r.y << ", " << r.width << ", " << r.height << "]";
  return s.str();
}
void check_colour(const ColorImage& rgb) {
  if (rgb.empty() || rgb.data.size() < rgb.pixels() * 3)
    throw InvalidInput("tracker.opencv: the frame has no colour image");
}

int kcf_modes(const std::vector<std::string>& names) {
  int m = 0;
  for (const auto& n : names) m |= n == "gray" ? cv::TrackerKCF::GRAY : n == "cn" ? cv::TrackerKCF::CN : 0;
  return m;
}
std::vector<std::string> kcf_names(int modes) {
  std::vector<std::string> out;
  if (modes & cv::TrackerKCF::GRAY) out.push_back("gray");
  if (modes & cv::TrackerKCF::CN) out.push_back("cn");
  return out;
}
// Feature channels of each KCF mode: gray 1, colour names 10.
int kcf_channels(const std::vector<std::string>& names) {
  int c = 0;
  for (const auto& n : names) c += n == "gray" ? 1 : n == "cn" ? 10 : 0;
  return c;
}

// The settings that are the same field in cv::Tracker*::Params (same name, float for double).
#define PERSPECTA_KCF_FIELDS(X)                                                                                   \
  X(detect_thresh) X(sigma) X(lambda) X(interp_factor) X(output_sigma_factor) X(pca_learning_rate) X(resize)     \
  X(max_patch_size) X(split_coeff) X(wrap_kernel) X(compress_feature) X(compressed_size)
#define PERSPECTA_CSRT_FIELDS(X)                                                                                  \
  X(use_hog) X(use_color_names) X(use_gray) X(use_rgb) X(use_channel_weights) X(use_segmentation)               \
  X(window_function) X(kaiser_alpha) X(cheb_attenuation) X(padding) X(template_size) X(gsl_sigma) X(filter_lr)  \
  X(weights_lr) X(admm_iterations) X(histogram_bins) X(histogram_lr) X(background_ratio) X(number_of_scales)    \
  X(scale_step) X(scale_lr) X(scale_sigma_factor) X(psr_threshold)
#define PERSPECTA_TO(f) to.f = decltype(to.f)(from.f);

cv::TrackerKCF::Params kcf_params(const KcfSettings& from) {
  cv::TrackerKCF::Params to;
  PERSPECTA_KCF_FIELDS(PERSPECTA_TO)
  to.desc_npca = kcf_modes(from.features);
  to.desc_pca = kcf_modes(from.compressed_features);
  return to;
}

cv::TrackerCSRT::Params csrt_params(const CsrtSettings& from) {
  cv::TrackerCSRT::Params to;
  PERSPECTA_CSRT_FIELDS(PERSPECTA_TO)
  return to;
}

// Equal as OpenCV stores them (float for the reals).
template <class T>
bool same(const T& a, const T& b) {
  if constexpr (std::is_floating_point_v<T>) return float(a) == float(b);
  else return a == b;
}
}  // namespace

KcfSettings opencv_kcf_defaults() {
  const cv::TrackerKCF::Params from;
  KcfSettings to;
  PERSPECTA_KCF_FIELDS(PERSPECTA_TO)
  to.features = kcf_names(from.desc_npca);
  to.compressed_features = kcf_names(from.desc_pca);
  return to;
}

CsrtSettings opencv_csrt_defaults() {
  const cv::TrackerCSRT::Params from;
  CsrtSettings to;
  PERSPECTA_CSRT_FIELDS(PERSPECTA_TO)
  return to;
}

#define PERSPECTA_DIFF(f) \
  if (!same(a.f, b.f)) out.push_back(#f);
std::vector<std::string> differences(const KcfSettings& a, const KcfSettings& b) {
  std::vector<std::string> out;
  PERSPECTA_KCF_FIELDS(PERSPECTA_DIFF)
  PERSPECTA_DIFF(features)
  PERSPECTA_DIFF(compressed_features)
  return out;
}
std::vector<std::string> differences(const CsrtSettings& a, const CsrtSettings& b) {
  std::vector<std::string> out;
  PERSPECTA_CSRT_FIELDS(PERSPECTA_DIFF)
  return out;
}

std::string check_settings(OpenCvTrackerKind kind, const OpenCvTrackerSettings& s) {
  if (kind == OpenCvTrackerKind::kcf) {
    const KcfSettings& k = s.kcf;
    if (k.features.empty() && k.compressed_features.empty())
      return "kcf_features and kcf_compressed_features are both empty: KCF needs at least one feature";
    if (k.compress_feature && !k.compressed_features.empty() && k.compressed_size > kcf_channels(k.compressed_features))
      return "kcf_compressed_size " + std::to_string(k.compressed_size) + " is above the " +
             std::to_string(kcf_channels(k.compressed_features)) +
             " channels of kcf_compressed_features (gray has 1, cn 10)";
  } else {
    const CsrtSettings& c = s.csrt;
    if (!c.use_hog && !c.use_color_names && !c.use_gray && !c.use_rgb)
      return "csrt_use_hog, csrt_use_color_names, csrt_use_gray and csrt_use_rgb are all false: CSRT needs a feature";
  }
  return "";
}

OpenCvTracker::OpenCvTracker(OpenCvTrackerKind kind, OpenCvTrackerSettings settings) : impl_(std::make_unique<Impl>()) {
  if (std::string e = check_settings(kind, settings); !e.empty()) throw InvalidInput("tracker.opencv: " + e);
  impl_->kind = kind;
  impl_->settings = std::move(settings);
}
OpenCvTracker::~OpenCvTracker() = default;
OpenCvTracker::OpenCvTracker(OpenCvTracker&&) noexcept = default;
OpenCvTracker& OpenCvTracker::operator=(OpenCvTracker&&) noexcept = default;

void OpenCvTracker::initialise(const ColorImage& rgb, const DepthImage& depth, const Rect& box,
                               const Eigen::Vector2d& point) {
  check_colour(rgb);
  if (!std::isfinite(box.x) || !std::isfinite(box.y) || !std::isfinite(box.width) || !std::isfinite(box.height))
    throw InvalidInput("tracker.opencv: initial box " + rect_text(box) + " is not finite");
  const cv::Rect r(int(std::lround(box.x)), int(std::lround(box.y)), int(std::lround(box.width)),
                   int(std::lround(box.height)));
  if (r.width < 4 || r.height < 4)
    throw InvalidInput("tracker.opencv: initial box " + rect_text(box) + " is smaller than 4x4 pixels");
  if (r.x < 0 || r.y < 0 || r.x + r.width > rgb.width || r.y + r.height > rgb.height)
    throw InvalidInput("tracker.opencv: initial box " + rect_text(box) + " is not inside the " +
                       std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + " image");
  if (!point.allFinite()) throw InvalidInput("tracker.opencv: click point is not finite");
  try {
    if (impl_->kind == OpenCvTrackerKind::csrt)
      impl_->tracker = cv::TrackerCSRT::create(csrt_params(impl_->settings.csrt));
    else
      impl_->tracker = cv::TrackerKCF::create(kcf_params(impl_->settings.kcf));
    impl_->tracker->init(view(rgb), r);
  } catch (const cv::Exception& e) {
    impl_->tracker.release();
    throw InvalidInput("tracker.opencv: OpenCV refused to start with these settings: " + e.msg);
  }
  impl_->width = rgb.width;
  impl_->height = rgb.height;
  state_.box = {double(r.x), double(r.y), double(r.width), double(r.height)};
  offset_rel_ = {(point.x() - r.x) / r.width, (point.y() - r.y) / r.height};
  state_.point = point;
  state_.valid = true;
  state_.depth_m = median_depth(depth, int(std::lround(point.x())), int(std::lround(point.y())));
}

const OpenCvTrackState& OpenCvTracker::update(const ColorImage& rgb, const DepthImage& depth) {
  if (!impl_->tracker) throw RuntimeFailure("tracker.opencv: update before initialise");
  check_colour(rgb);
  if (rgb.width != impl_->width || rgb.height != impl_->height)
    throw InvalidInput("tracker.opencv: frame size changed within a sequence");
  cv::Rect r;
  state_.valid = impl_->tracker->update(view(rgb), r);
  if (state_.valid && r.width > 0 && r.height > 0) {
    state_.box = {double(r.x), double(r.y), double(r.width), double(r.height)};
    state_.point = {r.x + offset_rel_.x() * r.width, r.y + offset_rel_.y() * r.height};
  }
  const double z = median_depth(depth, int(std::lround(state_.point.x())), int(std::lround(state_.point.y())));
  if (z > 0) state_.depth_m = z;
  return state_;
}

void OpenCvTrackerNode::configure(Spec& s) {
  s.describe(
      "OpenCV contrib's trackers as baselines: CSRT (discriminative correlation filter with channel and spatial "
      "reliability) or KCF (kernelised correlation filter). Colour only; the depth at the carried click point is "
      "reported as depth_m. score is 1 when OpenCV reports success, else 0.");
  s.param(algorithm_, "algorithm", "which OpenCV tracker", OpenCvTrackerKind::csrt,
          {{OpenCvTrackerKind::csrt, "csrt"}, {OpenCvTrackerKind::kcf, "kcf"}});
  // Each default is the settings struct's (OpenCV's own); ranges are what OpenCV can run.
  KcfSettings& k = settings_.kcf;
  s.param(k.detect_thresh, "kcf_detect_thresh", "KCF: peak response below this loses the target", k.detect_thresh).range(0, 1);
  s.param(k.sigma, "kcf_sigma", "KCF: Gaussian kernel bandwidth", k.sigma).range(1e-4, 10);
  s.param(k.lambda, "kcf_lambda", "KCF: regularisation", k.lambda).range(0, 1);
  s.param(k.interp_factor, "kcf_interp_factor", "KCF: model adaptation rate per frame", k.interp_factor).range(0, 1);
  s.param(k.output_sigma_factor, "kcf_output_sigma_factor", "KCF: label bandwidth relative to the target size",
          k.output_sigma_factor).range(1e-3, 1);
  s.param(k.pca_learning_rate, "kcf_pca_learning_rate", "KCF: compression learning rate", k.pca_learning_rate).range(0, 1);
  s.param(k.resize, "kcf_resize", "KCF: shrink targets larger than kcf_max_patch_size pixels", k.resize);
  s.param(k.max_patch_size, "kcf_max_patch_size", "KCF: target size in pixels above which it is shrunk", k.max_patch_size)
      .range(16, 1e7);
  s.param(k.split_coeff, "kcf_split_coeff", "KCF: split the training coefficients in two matrices", k.split_coeff);
  s.param(k.wrap_kernel, "kcf_wrap_kernel", "KCF: wrap around the kernel values", k.wrap_kernel);
  s.param(k.compress_feature, "kcf_compress_feature", "KCF: PCA-compress kcf_compressed_features", k.compress_feature);
  s.param(k.compressed_size, "kcf_compressed_size", "KCF: feature size after compression", k.compressed_size).range(1, 11);
  s.param(k.features, "kcf_features", "KCF: features used as they are (gray, cn = colour names)", k.features)
      .choices({"gray", "cn"});
  s.param(k.compressed_features, "kcf_compressed_features", "KCF: features that are PCA-compressed (gray, cn)",
          k.compressed_features)
      .choices({"gray", "cn"});
  CsrtSettings& c = settings_.csrt;
  s.param(c.use_hog, "csrt_use_hog", "CSRT: HOG features", c.use_hog);
  s.param(c.use_color_names, "csrt_use_color_names", "CSRT: colour-names features", c.use_color_names);
  s.param(c.use_gray, "csrt_use_gray", "CSRT: grey-level feature", c.use_gray);
  s.param(c.use_rgb, "csrt_use_rgb", "CSRT: RGB features", c.use_rgb);
  s.param(c.use_channel_weights, "csrt_use_channel_weights", "CSRT: channel reliability weights", c.use_channel_weights);
  s.param(c.use_segmentation, "csrt_use_segmentation", "CSRT: spatial reliability map from colour segmentation",
          c.use_segmentation);
  s.param(c.window_function, "csrt_window_function", "CSRT: window function", c.window_function)
      .choices({"hann", "cheb", "kaiser"});
  s.param(c.kaiser_alpha, "csrt_kaiser_alpha", "CSRT: alpha of the kaiser window", c.kaiser_alpha).range(0, 100);
  s.param(c.cheb_attenuation, "csrt_cheb_attenuation", "CSRT: attenuation of the cheb window (dB)", c.cheb_attenuation)
      .range(1, 200);
  s.param(c.padding, "csrt_padding", "CSRT: search area relative to the target", c.padding).range(1, 10);
  s.param(c.template_size, "csrt_template_size", "CSRT: template size in pixels", c.template_size).range(16, 1000);
  s.param(c.gsl_sigma, "csrt_gsl_sigma", "CSRT: bandwidth of the desired response", c.gsl_sigma).range(0.01, 10);
  s.param(c.filter_lr, "csrt_filter_lr", "CSRT: filter learning rate", c.filter_lr).range(0, 1);
  s.param(c.weights_lr, "csrt_weights_lr", "CSRT: channel-weights learning rate", c.weights_lr).range(0, 1);
  s.param(c.admm_iterations, "csrt_admm_iterations", "CSRT: ADMM iterations per filter update", c.admm_iterations)
      .range(1, 100);
  s.param(c.histogram_bins, "csrt_histogram_bins", "CSRT: colour histogram bins per channel (segmentation)",
          c.histogram_bins)
      .range(2, 256);
  s.param(c.histogram_lr, "csrt_histogram_lr", "CSRT: histogram learning rate", c.histogram_lr).range(0, 1);
  s.param(c.background_ratio, "csrt_background_ratio", "CSRT: background area relative to the target (segmentation)",
          c.background_ratio)
      .range(1, 10);
  s.param(c.number_of_scales, "csrt_number_of_scales", "CSRT: scales searched per frame", c.number_of_scales).range(1, 101);
  s.param(c.scale_step, "csrt_scale_step", "CSRT: ratio between neighbouring scales", c.scale_step).range(1.001, 2);
  s.param(c.scale_lr, "csrt_scale_lr", "CSRT: scale filter learning rate", c.scale_lr).range(0, 1);
  s.param(c.scale_sigma_factor, "csrt_scale_sigma_factor", "CSRT: bandwidth of the scale response", c.scale_sigma_factor)
      .range(0.01, 10);
  s.param(c.psr_threshold, "csrt_psr_threshold", "CSRT: peak-to-sidelobe ratio below this loses the target",
          c.psr_threshold)
      .range(0, 1);
}

void OpenCvTrackerNode::open(Context&) {
  if (std::string e = check_settings(algorithm_, settings_); !e.empty())
    throw InvalidInput("tracker.opencv: " + e);
}

void OpenCvTrackerNode::initialise(const RgbdFrame& frame, const Rect& box, const Eigen::Vector2d& point) {
  tracker_ = std::make_unique<OpenCvTracker>(algorithm_, settings_);
  tracker_->initialise(frame.rgb, frame.depth, box, point);
}

ObjectTrack OpenCvTrackerNode::update(const RgbdFrame& frame) {
  if (!tracker_) throw RuntimeFailure("tracker.opencv: update before initialise");
  const auto& s = tracker_->update(frame.rgb, frame.depth);
  ObjectTrack t;
  t.valid = s.valid;
  t.box = s.box;
  t.point = s.point;
  t.score = s.valid ? 1.0 : 0.0;
  t.depth_m = s.depth_m;
  return t;
}

}  // namespace perspecta::tracking
