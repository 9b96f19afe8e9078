#include "perspecta/synthetic/truth_message.hpp"

#include "perspecta/roles/head_object_table.hpp"

namespace perspecta::synthetic {

SceneTruth to_scene_truth(const FrameTruth& t) {
  SceneTruth s;
  s.index = t.index;
  s.T_R_K = t.T_R_K;
  s.T_W_R = t.T_W_R;
  const Eigen::Isometry3d T_K_W = (t.T_W_R * t.T_R_K).inverse();
  const Eigen::Isometry3d T_R_W = t.T_W_R.inverse();

  s.heads.index = s.skeleton.index = s.objects.index = t.index;
  s.heads.T_R_K = s.skeleton.T_R_K = t.T_R_K;
  for (const auto& h : t.heads) {
    HeadPose hp;
    hp.id = h.id;
    hp.centre_K = T_K_W * h.T_W_G.translation();
    hp.T_K_H = T_K_W * h.T_W_H;
    hp.confidence = 1.0;
    s.heads.heads.push_back(hp);
    s.skeleton.positions_K.push_back(T_K_W * h.skeleton_W);
  }
  for (const auto& o : t.objects) {
    Object ob;
    ob.id = o.id;
    ob.label = o.label;
    ob.position_R = T_R_W * o.centre_W;
    ob.radius = o.radius;
    ob.confidence = 1.0;
    s.objects.objects.push_back(ob);
    s.object_poses_K.push_back(T_K_W * o.T_W_O);
  }

  // S and L of the true heads and objects above (row j head j, column i object i).
  VisibilityMatrix& v = s.visibility;
  SideMatrix& sd = s.sides;
  set_head_object_header(v, s.heads, s.objects);
  set_head_object_header(sd, s.heads, s.objects);
  for (std::size_t k = 0; k < t.sights.size(); ++k) {
    const auto& sg = t.sights[k];
    LineOfSight los;
    los.visible = sg.visible;
    los.from_K = T_K_W * sg.from_W;
    los.to_K = T_K_W * sg.to_W;
    los.end_K = T_K_W * sg.end_W;
    v.traces.push_back(los);
    sd.sides.push_back(Side(int(t.sides[k])));
    sd.azimuth_rad.push_back(t.azimuth[k]);
  }
  return s;
}

}  // namespace perspecta::synthetic
