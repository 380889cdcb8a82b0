#include <hydronet/vehicle/wheel_stations.hpp>

#include <Eigen/LU>

namespace hydronet {

const std::vector<std::string>& WheelStations::mode_names() {
  static const std::vector<std::string> names{"bounce", "pitch", "roll", "warp", "pitch_left", "pitch_right"};
  return names;
}

void wheel_station_transforms(double a, double b, double b_wm, double b_wr, const double l[6],
                              Eigen::MatrixXd& f, Eigen::MatrixXd& dv) {
  f.resize(6, 6);
  f << 1, 1, 1, 1, 1, 1,                                              //
      a, a, -b, -b, -b, -b,                                           //
      l[0], -l[1], l[2], -l[3], l[4], -l[5],                          //
      l[0] * a, -l[1] * a, -l[2] * b, l[3] * b, -l[4] * b, l[5] * b,  //
      0, 0, b_wm, 0, -b_wr, 0,                                        //
      0, 0, 0, b_wm, 0, -b_wr;
  dv = f.inverse().transpose();
}

}  // namespace hydronet
