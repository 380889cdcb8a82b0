// Wheel-station modes of a tri-axle truck with a tandem bogie (Ding et al.
// 2016 eqs. 12-14). Corner order [fl, fr, ml, mr, rl, rr]; mode order
// [bounce, pitch, roll, warp, pitch_left, pitch_right]:
//   F_TCM = [[1, 1, 1, 1, 1, 1],
//            [a, a, -b, -b, -b, -b],
//            [l_fl, -l_fr, l_ml, -l_mr, l_rl, -l_rr],
//            [l_fl a, -l_fr a, -l_ml b, l_mr b, -l_rl b, l_rr b],
//            [0, 0, b_wm, 0, -b_wr, 0],
//            [0, 0, 0, b_wm, 0, -b_wr]]
// mode forces F_M = F_TCM F, mode displacements z_M = DV_TCM z with
// DV_TCM = (F_TCM^-1)^T, so F_M^T z_M = F^T z (power is conserved).
// a: CG to front axle, b: CG to bogie pivot, b_wm, b_wr: pivot to middle and
// rear axle, l: lateral half spacing of each corner (from the strut points).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hydronet {

struct WheelStations {
  bool defined = false;
  std::vector<int> struts;  // corner -> strut index
  std::vector<int> tyres;   // corner -> tyre index
  double a = 0, b = 0, b_wm = 0, b_wr = 0;
  Eigen::MatrixXd f_tcm;   // 6 x 6
  Eigen::MatrixXd dv_tcm;  // 6 x 6
  static const std::vector<std::string>& mode_names();
};

// Builds F_TCM and DV_TCM from the geometry; lateral[i] = |y| of corner i.
void wheel_station_transforms(double a, double b, double b_wm, double b_wr, const double lateral[6],
                              Eigen::MatrixXd& f_tcm, Eigen::MatrixXd& dv_tcm);

}  // namespace hydronet
