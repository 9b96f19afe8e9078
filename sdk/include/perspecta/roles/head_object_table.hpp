// The head x object table that S (VisibilityMatrix), L (SideMatrix) and P (PerceptionMatrix)
// share (paper A §III-A: row j is person j's head, column i object i): the frame index, the
// numbers of heads and objects, their ids and the objects' labels, filled from the heads and
// objects the matrix is computed from. The occlusion-tracer and spatial-judge roles and
// perspective.matrix fill their headers with it.
#pragma once

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"

namespace perspecta {

// Sets the header of `m` (a VisibilityMatrix, SideMatrix or PerceptionMatrix); the entries
// (traces, sides, entries) are the caller's.
template <class Matrix>
void set_head_object_header(Matrix& m, const HeadPoses& heads, const Objects& objects) {
  m.index = heads.index;
  m.heads = int(heads.heads.size());
  m.objects = int(objects.objects.size());
  m.head_ids.clear();
  m.object_ids.clear();
  m.object_labels.clear();
  for (const auto& h : heads.heads) m.head_ids.push_back(h.id);
  for (const auto& o : objects.objects) {
    m.object_ids.push_back(o.id);
    m.object_labels.push_back(o.label);
  }
}

}  // namespace perspecta
