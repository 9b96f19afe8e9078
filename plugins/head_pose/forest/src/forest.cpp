#include "perspecta/head_pose/forest.hpp"

#include <cmath>
#include <string>

#include "perspecta/errors.hpp"

namespace perspecta::head_pose {

namespace {

bool rect_inside(int x, int y, int w, int h, int pw, int ph) {
  return x >= 0 && y >= 0 && w >= 1 && h >= 1 && x + w <= pw && y + h <= ph;
}

}  // namespace

void validate_tree(const Tree& tree, int patch_width, int patch_height, const std::string& what) {
  const auto fail = [&](const std::string& msg) { throw InvalidInput(what + ": " + msg); };
  if (tree.nodes.empty()) fail("tree has no nodes");
  const auto n = static_cast<std::int64_t>(tree.nodes.size());
  for (std::int64_t i = 0; i < n; ++i) {
    const TreeNode& node = tree.nodes[i];
    const std::string at = "node " + std::to_string(i) + ": ";
    if (node.is_leaf()) {
      if (node.leaf < 0 || node.leaf >= static_cast<std::int64_t>(tree.leaves.size()))
        fail(at + "leaf index " + std::to_string(node.leaf) + " outside [0, " + std::to_string(tree.leaves.size()) +
             ")");
      continue;
    }
    // Children must come after their parent: this rules out cycles.
    if (node.left <= i || node.left + 1 >= n)
      fail(at + "child index " + std::to_string(node.left) + " invalid for " + std::to_string(n) + " nodes");
    const SplitTest& t = node.test;
    if (!rect_inside(t.x1, t.y1, t.w1, t.h1, patch_width, patch_height) ||
        !rect_inside(t.x2, t.y2, t.w2, t.h2, patch_width, patch_height))
      fail(at + "test rectangle outside the " + std::to_string(patch_width) + "x" + std::to_string(patch_height) +
           " patch");
    if (!std::isfinite(t.threshold)) fail(at + "threshold is not finite");
  }
  for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
    const Leaf& leaf = tree.leaves[l];
    if (!std::isfinite(leaf.p_head) || !leaf.offset_mm.allFinite() || !leaf.angles_deg.allFinite() ||
        !std::isfinite(leaf.trace) || !leaf.angle_sd_deg.allFinite() || (leaf.angle_sd_deg.array() < 0).any())
      fail("leaf " + std::to_string(l) + " holds a non-finite value or a negative angle spread");
  }
}

}  // namespace perspecta::head_pose
