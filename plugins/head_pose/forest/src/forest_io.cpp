#include "perspecta/head_pose/forest_io.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/message.hpp"

namespace perspecta::head_pose {

namespace fs = std::filesystem;

namespace {

std::vector<char> read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidInput(file.string() + ": cannot open the forest file for reading");
  std::vector<char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InvalidInput(file.string() + ": read error");
  return data;
}

// Little-endian cursor over a byte buffer that names the file and offset when data runs out.
class Reader {
 public:
  Reader(const std::vector<char>& data, std::string what) : data_(data), what_(std::move(what)) {}

  template <class T>
  T get(const char* field) {
    if (pos_ + sizeof(T) > data_.size())
      throw InvalidInput(what_ + ": truncated file: " + std::to_string(data_.size()) + " bytes, ended while reading " +
                         field + " at byte " + std::to_string(pos_));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::size_t bytes, const std::string& what) const {
    if (pos_ + bytes > data_.size())
      throw InvalidInput(what_ + ": truncated file: " + what + " needs " + std::to_string(bytes) + " bytes at byte " +
                         std::to_string(pos_) + ", file has " + std::to_string(data_.size()));
  }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return data_.size(); }
  const char* at(std::size_t p) const { return data_.data() + p; }
  void skip(std::size_t n) { pos_ += n; }
  const std::string& what() const { return what_; }

 private:
  const std::vector<char>& data_;
  std::string what_;
  std::size_t pos_ = 0;
};

[[noreturn]] void malformed(const std::string& what, const std::string& msg) {
  throw InvalidInput(what + ": malformed forest file: " + msg);
}

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

std::uint64_t fnv1a(const char* p, std::size_t n) {
  Hasher h;
  h.add(p, n);
  return h.digest();
}

}  // namespace

Tree read_release_tree(const fs::path& file, int* patch_width, int* patch_height) {
  const std::vector<char> data = read_all(file);
  const std::string what = file.string();
  Reader r(data, what);
  const int max_depth = r.get<std::int32_t>("max_depth");
  const int n_leaves = r.get<std::int32_t>("number of leaves");
  const int pw = r.get<std::int32_t>("patch width");
  const int ph = r.get<std::int32_t>("patch height");
  const int channels = r.get<std::int32_t>("number of channels");
  if (max_depth < 0 || max_depth > 24) malformed(what, "max_depth " + std::to_string(max_depth) + " outside [0, 24]");
  if (pw < 1 || ph < 1 || pw > 1024 || ph > 1024)
    malformed(what, "patch size " + std::to_string(pw) + "x" + std::to_string(ph) + " outside [1, 1024]");
  if (channels != 1) malformed(what, "expected 1 feature channel (depth), found " + std::to_string(channels));
  if (n_leaves < 1) malformed(what, "number of leaves " + std::to_string(n_leaves) + " must be positive");

  const std::int64_t table_size = (std::int64_t(1) << (max_depth + 1)) - 1;
  constexpr std::size_t kNodeBytes = 13 * 4;
  constexpr std::size_t kLeafBytes = 9 * 4;
  r.need(std::size_t(table_size) * kNodeBytes + std::size_t(n_leaves) * kLeafBytes,
         "the node table (" + std::to_string(table_size) + " nodes) and " + std::to_string(n_leaves) + " leaves");
  const std::size_t table_start = r.pos();
  const auto field = [&](std::int64_t node, int k) {
    std::int32_t v;
    std::memcpy(&v, r.at(table_start + std::size_t(node) * kNodeBytes + 8 + 4 * k), 4);
    return v;
  };

  // Re-pack the reachable part of the complete table; children stay adjacent.
  Tree tree;
  tree.max_depth = max_depth;
  std::deque<std::pair<std::int64_t, std::int32_t>> queue;   // (table index, compact index)
  tree.nodes.emplace_back();
  queue.emplace_back(0, 0);
  while (!queue.empty()) {
    const auto [src, dst] = queue.front();
    queue.pop_front();
    const std::int32_t leaf = field(src, 0);
    TreeNode node;
    if (leaf >= 0) {
      if (leaf >= n_leaves)
        malformed(what, "node " + std::to_string(src) + " names leaf " + std::to_string(leaf) + " of " +
                            std::to_string(n_leaves));
      node.leaf = leaf;
    } else if (leaf == -1) {
      const std::int64_t left = 2 * src + 1;
      if (left + 1 >= table_size)
        malformed(what, "split node " + std::to_string(src) + " on the last level has no children");
      if (field(src, 9) != 0)
        malformed(what, "node " + std::to_string(src) + " uses channel " + std::to_string(field(src, 9)) +
                            ", only channel 0 (depth) exists");
      node.test.x1 = std::int16_t(field(src, 1));
      node.test.y1 = std::int16_t(field(src, 2));
      node.test.x2 = std::int16_t(field(src, 3));
      node.test.y2 = std::int16_t(field(src, 4));
      node.test.w1 = std::int16_t(field(src, 5));
      node.test.h1 = std::int16_t(field(src, 6));
      node.test.w2 = std::int16_t(field(src, 7));
      node.test.h2 = std::int16_t(field(src, 8));
      for (int k = 1; k <= 8; ++k)
        if (field(src, k) < -32768 || field(src, k) > 32767)
          malformed(what, "node " + std::to_string(src) + " rectangle value out of range");
      node.test.threshold = float(field(src, 10));
      node.left = std::int32_t(tree.nodes.size());
      tree.nodes.emplace_back();
      tree.nodes.emplace_back();
      queue.emplace_back(left, node.left);
      queue.emplace_back(left + 1, node.left + 1);
    } else {
      malformed(what, "node " + std::to_string(src) + " has leaf field " + std::to_string(leaf) +
                          " (expected -1 or a leaf index)");
    }
    tree.nodes[dst] = node;
  }

  r.skip(std::size_t(table_size) * kNodeBytes);
  tree.leaves.resize(n_leaves);
  for (int l = 0; l < n_leaves; ++l) {
    Leaf& leaf = tree.leaves[l];
    r.get<std::int32_t>("leaf index");
    leaf.p_head = r.get<float>("leaf p_head");
    for (int k = 0; k < 3; ++k) leaf.offset_mm[k] = r.get<float>("leaf offset");
    for (int k = 0; k < 3; ++k) leaf.angles_deg[k] = r.get<float>("leaf angles");
    leaf.trace = r.get<float>("leaf trace");
  }
  if (r.pos() != r.size())
    malformed(what, std::to_string(r.size() - r.pos()) + " unexpected bytes after the last leaf");
  validate_tree(tree, pw, ph, what);
  if (patch_width) *patch_width = pw;
  if (patch_height) *patch_height = ph;
  return tree;
}

Forest read_release_forest(const fs::path& folder, int max_trees) {
  fs::path dir = folder;
  const auto tree_file = [](const fs::path& d, int i) {
    char name[32];
    std::snprintf(name, sizeof name, "tree%03d.bin", i);
    return d / name;
  };
  if (!fs::exists(tree_file(dir, 0)) && fs::exists(tree_file(dir / "trees", 0))) dir = dir / "trees";
  if (!fs::exists(tree_file(dir, 0)))
    throw InvalidInput(folder.string() + ": no release trees found (expected tree000.bin, tree001.bin, ... in it or "
                                         "in its trees/ folder)");
  Forest forest;
  forest.source = dir.string();
  forest.description = "Fanelli et al. DAGM 2011 release trees";
  for (int i = 0; max_trees <= 0 || i < max_trees; ++i) {
    const fs::path f = tree_file(dir, i);
    if (!fs::exists(f)) break;
    int pw = 0, ph = 0;
    forest.trees.push_back(read_release_tree(f, &pw, &ph));
    if (i == 0) {
      forest.patch_width = pw;
      forest.patch_height = ph;
    } else if (pw != forest.patch_width || ph != forest.patch_height) {
      throw InvalidInput(f.string() + ": patch size " + std::to_string(pw) + "x" + std::to_string(ph) +
                         " differs from tree000's " + std::to_string(forest.patch_width) + "x" +
                         std::to_string(forest.patch_height));
    }
  }
  return forest;
}

Forest read_forest(const fs::path& file) {
  const std::vector<char> data = read_all(file);
  const std::string what = file.string();
  if (data.size() < 8 || std::memcmp(data.data(), kForestMagic, 8) != 0)
    malformed(what, "does not start with the perspecta forest magic \"PSPFRST\"");
  if (data.size() < 8 + 8) malformed(what, "truncated file: header incomplete");
  // Checksum first: a truncated or corrupted file is reported as such, not as a strange value.
  const std::size_t body = data.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, data.data() + body, 8);
  Reader r(data, what);
  r.skip(8);
  const std::uint32_t version = r.get<std::uint32_t>("version");
  if (version != 1 && version != 2)
    malformed(what, "version " + std::to_string(version) + " is not supported (this build reads versions 1 and 2)");
  if (fnv1a(data.data(), body) != stored)
    malformed(what, "checksum mismatch (the file is truncated or corrupted; " + std::to_string(data.size()) + " bytes)");

  Forest forest;
  forest.source = what;
  forest.patch_width = int(r.get<std::uint32_t>("patch width"));
  forest.patch_height = int(r.get<std::uint32_t>("patch height"));
  const std::uint32_t n_trees = r.get<std::uint32_t>("number of trees");
  if (forest.patch_width < 1 || forest.patch_height < 1 || forest.patch_width > 1024 || forest.patch_height > 1024)
    malformed(what, "patch size outside [1, 1024]");
  if (n_trees < 1 || n_trees > 1000) malformed(what, "number of trees " + std::to_string(n_trees) + " outside [1, 1000]");
  const std::uint32_t desc_len = r.get<std::uint32_t>("description length");
  r.need(desc_len, "the description");
  forest.description.assign(r.at(r.pos()), desc_len);
  r.skip(desc_len);
  if (version >= 2) {
    const std::uint32_t flags = r.get<std::uint32_t>("flags");
    if (flags > 3) malformed(what, "flags " + std::to_string(flags) + " (expected bits 0 and 1 only)");
    forest.has_angle_spread = (flags & 2u) != 0;
    AngleCalibration& c = forest.calibration;
    c.present = (flags & 1u) != 0;
    c.pitch_offset_deg = r.get<float>("calibration pitch offset");
    c.pitch_gain = r.get<float>("calibration pitch gain");
    c.yaw_offset_deg = r.get<float>("calibration yaw offset");
    c.yaw_gain = r.get<float>("calibration yaw gain");
    for (double v : {c.pitch_offset_deg, c.pitch_gain, c.yaw_offset_deg, c.yaw_gain})
      if (!std::isfinite(v)) malformed(what, "calibration holds a non-finite value");
    AngleEstimation& e = forest.estimation;
    e.weight_floor_deg = r.get<float>("angle weight floor");
    e.max_spread_deg = r.get<float>("maximum angle spread");
    e.mode_radius_deg = r.get<float>("angle mode radius");
    for (double v : {e.weight_floor_deg, e.max_spread_deg, e.mode_radius_deg})
      if (!(v >= 0 && v <= 180))
        malformed(what, "angle estimation setting " + std::to_string(v) + " outside [0, 180] degrees");
  }
  const std::size_t leaf_bytes = version >= 2 ? 44 : 32;

  for (std::uint32_t t = 0; t < n_trees; ++t) {
    Tree tree;
    tree.max_depth = int(r.get<std::uint32_t>("tree depth"));
    const std::uint32_t n_nodes = r.get<std::uint32_t>("number of nodes");
    const std::uint32_t n_leaves = r.get<std::uint32_t>("number of leaves");
    r.need(std::size_t(n_nodes) * 28 + std::size_t(n_leaves) * leaf_bytes,
           "tree " + std::to_string(t) + " (" + std::to_string(n_nodes) + " nodes, " + std::to_string(n_leaves) +
               " leaves)");
    tree.nodes.resize(n_nodes);
    for (TreeNode& n : tree.nodes) {
      SplitTest& s = n.test;
      s.x1 = r.get<std::int16_t>("x1");
      s.y1 = r.get<std::int16_t>("y1");
      s.w1 = r.get<std::int16_t>("w1");
      s.h1 = r.get<std::int16_t>("h1");
      s.x2 = r.get<std::int16_t>("x2");
      s.y2 = r.get<std::int16_t>("y2");
      s.w2 = r.get<std::int16_t>("w2");
      s.h2 = r.get<std::int16_t>("h2");
      s.threshold = r.get<float>("threshold");
      n.left = r.get<std::int32_t>("left child");
      n.leaf = r.get<std::int32_t>("leaf index");
    }
    tree.leaves.resize(n_leaves);
    for (Leaf& l : tree.leaves) {
      l.p_head = r.get<float>("p_head");
      for (int k = 0; k < 3; ++k) l.offset_mm[k] = r.get<float>("offset");
      for (int k = 0; k < 3; ++k) l.angles_deg[k] = r.get<float>("angles");
      l.trace = r.get<float>("trace");
      if (version >= 2)
        for (int k = 0; k < 3; ++k) l.angle_sd_deg[k] = r.get<float>("angle spread");
    }
    validate_tree(tree, forest.patch_width, forest.patch_height, what + " (tree " + std::to_string(t) + ")");
    forest.trees.push_back(std::move(tree));
  }
  if (r.pos() != body) malformed(what, std::to_string(body - r.pos()) + " unexpected bytes before the checksum");
  return forest;
}

void write_forest(const Forest& forest, const fs::path& file, std::uint32_t version) {
  if (forest.trees.empty()) throw InvalidInput(file.string() + ": refusing to write a forest without trees");
  if (version != 1 && version != 2)
    throw InvalidInput(file.string() + ": cannot write forest file version " + std::to_string(version) +
                       " (versions 1 and 2 exist)");
  const AngleEstimation& est = forest.estimation;
  if (version == 1 && (forest.calibration.present || est.weight_floor_deg != 0 || est.max_spread_deg != 0 ||
                       est.mode_radius_deg != 0))
    throw InvalidInput(file.string() +
                       ": version 1 cannot hold the angle calibration or estimation settings (write version 2)");
  std::string out;
  out.append(kForestMagic, 8);
  put<std::uint32_t>(out, version);
  put<std::uint32_t>(out, std::uint32_t(forest.patch_width));
  put<std::uint32_t>(out, std::uint32_t(forest.patch_height));
  put<std::uint32_t>(out, std::uint32_t(forest.trees.size()));
  put<std::uint32_t>(out, std::uint32_t(forest.description.size()));
  out += forest.description;
  if (version >= 2) {
    const AngleCalibration& c = forest.calibration;
    put<std::uint32_t>(out, (c.present ? 1u : 0u) | (forest.has_angle_spread ? 2u : 0u));
    for (double v : {c.pitch_offset_deg, c.pitch_gain, c.yaw_offset_deg, c.yaw_gain}) put<float>(out, float(v));
    const AngleEstimation& e = forest.estimation;
    for (double v : {e.weight_floor_deg, e.max_spread_deg, e.mode_radius_deg}) put<float>(out, float(v));
  }
  for (std::size_t t = 0; t < forest.trees.size(); ++t) {
    const Tree& tree = forest.trees[t];
    validate_tree(tree, forest.patch_width, forest.patch_height, file.string() + " (tree " + std::to_string(t) + ")");
    put<std::uint32_t>(out, std::uint32_t(tree.max_depth));
    put<std::uint32_t>(out, std::uint32_t(tree.nodes.size()));
    put<std::uint32_t>(out, std::uint32_t(tree.leaves.size()));
    for (const TreeNode& n : tree.nodes) {
      const SplitTest& s = n.test;
      for (std::int16_t v : {s.x1, s.y1, s.w1, s.h1, s.x2, s.y2, s.w2, s.h2}) put<std::int16_t>(out, v);
      put<float>(out, s.threshold);
      put<std::int32_t>(out, n.left);
      put<std::int32_t>(out, n.leaf);
    }
    for (const Leaf& l : tree.leaves) {
      put<float>(out, l.p_head);
      for (int k = 0; k < 3; ++k) put<float>(out, l.offset_mm[k]);
      for (int k = 0; k < 3; ++k) put<float>(out, l.angles_deg[k]);
      put<float>(out, l.trace);
      if (version >= 2)
        for (int k = 0; k < 3; ++k) put<float>(out, l.angle_sd_deg[k]);
    }
  }
  put<std::uint64_t>(out, fnv1a(out.data(), out.size()));
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw InvalidInput(file.string() + ": cannot open for writing");
    os.write(out.data(), std::streamsize(out.size()));
    if (!os) throw InvalidInput(file.string() + ": write failed");
  }
  fs::rename(tmp, file);
}

Forest load_forest(const fs::path& path, int max_trees) {
  if (path.empty()) throw InvalidInput("forest path is empty");
  if (!fs::exists(path)) throw InvalidInput(path.string() + ": forest file or folder does not exist");
  if (fs::is_directory(path)) return read_release_forest(path, max_trees);
  char magic[8] = {};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InvalidInput(path.string() + ": cannot open the forest file for reading");
    in.read(magic, 8);
  }
  if (std::memcmp(magic, kForestMagic, 8) == 0) {
    Forest f = read_forest(path);
    if (max_trees > 0 && int(f.trees.size()) > max_trees) f.trees.resize(std::size_t(max_trees));
    return f;
  }
  if (path.extension() == ".bin") {
    Forest f;
    f.source = path.string();
    f.trees.push_back(read_release_tree(path, &f.patch_width, &f.patch_height));
    return f;
  }
  malformed(path.string(), "neither a perspecta forest (magic \"PSPFRST\") nor a release tree (.bin)");
}

}  // namespace perspecta::head_pose
