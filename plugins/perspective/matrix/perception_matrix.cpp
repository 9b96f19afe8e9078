#include "perspecta/perspective/perception_matrix.hpp"

#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "perspecta/roles/head_object_table.hpp"

namespace perspecta::perspective {

namespace {

// Index of each wanted id in `have`: positional when both lists are equal, else by id.
std::vector<int> match(const std::vector<int>& wanted, const std::vector<int>& have, const char* what,
                       const char* matrix) {
  std::vector<int> idx(wanted.size());
  if (wanted == have) {
    for (std::size_t k = 0; k < wanted.size(); ++k) idx[k] = int(k);
    return idx;
  }
  std::map<int, int> pos;
  for (std::size_t k = 0; k < have.size(); ++k)
    if (!pos.emplace(have[k], int(k)).second)
      throw RuntimeFailure(std::string("perspective.matrix: ") + matrix + " lists " + what + " id " +
                           std::to_string(have[k]) + " twice and does not match the inputs in order");
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    auto it = pos.find(wanted[k]);
    if (it == pos.end())
      throw RuntimeFailure(std::string("perspective.matrix: ") + what + " " + std::to_string(wanted[k]) +
                           " is missing from " + matrix + " (same tick, same heads and objects expected)");
    idx[k] = it->second;
  }
  return idx;
}

}  // namespace

PerceptionMatrix assemble_perception(const HeadPoses& heads, const Objects& objects, const VisibilityMatrix& S,
                                     const SideMatrix& L) {
  PerceptionMatrix P;
  set_head_object_header(P, heads, objects);
  if (S.traces.size() != std::size_t(S.heads) * std::size_t(S.objects))
    throw RuntimeFailure("perspective.matrix: visibility has " + std::to_string(S.traces.size()) + " traces for " +
                         std::to_string(S.heads) + " heads x " + std::to_string(S.objects) + " objects");
  if (L.sides.size() != std::size_t(L.heads) * std::size_t(L.objects))
    throw RuntimeFailure("perspective.matrix: sides has " + std::to_string(L.sides.size()) + " entries for " +
                         std::to_string(L.heads) + " heads x " + std::to_string(L.objects) + " objects");
  const auto sh = match(P.head_ids, S.head_ids, "head", "visibility");
  const auto so = match(P.object_ids, S.object_ids, "object", "visibility");
  const auto lh = match(P.head_ids, L.head_ids, "head", "sides");
  const auto lo = match(P.object_ids, L.object_ids, "object", "sides");
  P.entries.resize(std::size_t(P.heads) * P.objects);
  for (int j = 0; j < P.heads; ++j) {
    // Eq. 14: o^Hj = (T_R_K T_K_Hj)^-1 o^R.
    const Eigen::Isometry3d T_H_R = heads.T_R_H(std::size_t(j)).inverse();
    for (int i = 0; i < P.objects; ++i) {
      PerceptionEntry& e = P.entries[std::size_t(j) * P.objects + i];
      e.o_H = T_H_R * objects.objects[std::size_t(i)].position_R;
      e.visible = S.visible(sh[std::size_t(j)], so[std::size_t(i)]);
      e.side = L.at(lh[std::size_t(j)], lo[std::size_t(i)]);
    }
  }
  return P;
}

std::string format_person(const PerceptionMatrix& P, int j, const HeadPoses* heads) {
  std::ostringstream s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "P, frame %lld, person %d", static_cast<long long>(P.index),
                P.head_ids[std::size_t(j)]);
  s << buf;
  if (heads && std::size_t(j) < heads->heads.size()) {
    const HeadPose& h = heads->heads[std::size_t(j)];
    const Eigen::Vector3d n = heads->T_R_K * h.nose_K();
    const Eigen::Vector3d ypr = ypr_from_rotation(heads->T_R_H(std::size_t(j)).linear());
    std::snprintf(buf, sizeof buf, " (nose tip %.2f %.2f %.2f m in R, yaw %.1f pitch %.1f roll %.1f deg)", n.x(),
                  n.y(), n.z(), rad2deg(ypr.x()), rad2deg(ypr.y()), rad2deg(ypr.z()));
    s << buf;
  }
  s << ":\n";
  std::snprintf(buf, sizeof buf, "  %-4s %-14s %25s  %-9s %s\n", "id", "object", "o^H x, y, z (m)", "S", "L");
  s << buf;
  for (int i = 0; i < P.objects; ++i) {
    const PerceptionEntry& e = P.at(j, i);
    std::snprintf(buf, sizeof buf, "  %-4d %-14s %7.2f, %7.2f, %7.2f  %-9s %s\n", P.object_ids[std::size_t(i)],
                  P.object_labels[std::size_t(i)].c_str(), e.o_H.x(), e.o_H.y(), e.o_H.z(),
                  e.visible ? "visible" : "occluded", std::string(to_string(e.side)).c_str());
    s << buf;
  }
  return s.str();
}

void PerceptionMatrixNode::setup(Spec& s) {
  s.describe(
      "The perception matrix P (paper A §III-A): for each person and object, the object in the person's head frame "
      "(Eq. 14), visible / occluded (level 1) and left / central / right (level 2). Prints each person's row and "
      "writes one JSON line per frame.");
  s.input<HeadPoses>("heads", "the people");
  s.input<Objects>("objects", "the objects (robot frame R)");
  s.input<VisibilityMatrix>("visibility", "S from an occlusion tracer");
  s.input<SideMatrix>("sides", "L from a spatial judge");
  s.output<PerceptionMatrix>("perception", "P");
  s.param(print_, "print", "print each person's row of P", true);
  s.param(json_file_, "json_file", "JSON-lines file in the node's output folder (empty: none)", "perception.jsonl");
}

void PerceptionMatrixNode::open(Context& c) {
  if (json_file_.empty()) return;
  const std::filesystem::path p = std::filesystem::path(json_file_).is_absolute()
                                      ? std::filesystem::path(json_file_)
                                      : c.output_dir() / json_file_;
  json_.open(p);
  if (!json_) throw InvalidInput("perspective.matrix: json_file: cannot write " + p.string());
}

void PerceptionMatrixNode::process(Context& c) {
  auto heads = c.get<HeadPoses>("heads");
  auto objects = c.get<Objects>("objects");
  PerceptionMatrix P =
      assemble_perception(*heads, *objects, *c.get<VisibilityMatrix>("visibility"), *c.get<SideMatrix>("sides"));
  if (print_) {
    if (P.heads == 0) c.log("P, frame " + std::to_string(P.index) + ": nobody in view");
    for (int j = 0; j < P.heads; ++j) c.log(format_person(P, j, heads.get()));
  }
  if (json_.is_open()) {
    nlohmann::json j;
    P.to_json(j);
    json_ << j.dump() << '\n';
    json_.flush();
  }
  c.emit("perception", std::move(P));
}

void PerceptionMatrixNode::close() {
  if (json_.is_open()) json_.close();
}

}  // namespace perspecta::perspective
