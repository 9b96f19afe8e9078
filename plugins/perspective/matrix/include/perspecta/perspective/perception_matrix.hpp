// perspective.matrix: the perception matrix P of paper A §III-A, p_ij = (o_i^Hj, S_i^Hj,
// L_i^Hj), assembled from the level-1 (S) and level-2 (L) results.
#pragma once

#include <fstream>
#include <string>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/node.hpp"

namespace perspecta::perspective {

// Builds P. o_i^Hj follows Eq. 14 (o^H = T_H_K T_K_R o^R). S and L are matched to the
// heads and objects by id (by position when the ids are not unique); a head or object
// missing from S or L throws RuntimeFailure naming it.
PerceptionMatrix assemble_perception(const HeadPoses& heads, const Objects& objects, const VisibilityMatrix& S,
                                     const SideMatrix& L);

// A readable table of person j's row of P (one line per object).
std::string format_person(const PerceptionMatrix& P, int j, const HeadPoses* heads = nullptr);

class PerceptionMatrixNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  void close() override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  bool print_{};
  std::string json_file_;
  std::ofstream json_;
};

}  // namespace perspecta::perspective
