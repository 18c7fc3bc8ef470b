#pragma once
// Knee kinematics of Section II.B (MODEL.md §3): Models 1, 2, 3 and the pin.
#include <string_view>

#include "kneering/params.hpp"

namespace kneering {

enum class KneeModel {
  Pin,             // engineering pin joint: h = s_slide = 0, no rolling
  TwoCircles,      // Model 1
  Rolling,         // Model 2: ellipse rolling without sliding
  RollingSliding,  // Model 3: ellipse rolling and sliding, (7) and (8)
};
// "pin", "1", "2", "3"; throws InvalidInput otherwise.
KneeModel knee_model_from_string(std::string_view s);
std::string_view to_string(KneeModel m);

// Model 3 fits, theta in rad, results in m (eq. 7, 8 times a = r_maj) and
// their first and second theta-derivatives.
double model3_s_slide(double theta, double a);
double model3_s_slide_d1(double theta, double a);
double model3_h(double theta, double a);
double model3_h_d1(double theta, double a);
double model3_h_d2(double theta, double a);

// Ellipse radius of curvature at the contact after a flexion theta (MODEL.md §3).
double ellipse_rho(double theta, const KneeGeometry& g);
// Distance rolled, integral of rho over [0, theta] (exact, via elliptic integrals
// or adaptive quadrature to 1e-12 relative).
double ellipse_s_roll(double theta, const KneeGeometry& g);

// Everything one row of `kneering-cli knee` prints, SI.
struct KneeKinematics {
  double theta = 0;    // rad
  double contact = 0;  // contact position from the IPTC, m
  double s_roll = 0;   // m
  double s_slide = 0;  // m
  double h = 0;        // m
  double rho = 0;      // radius of curvature at the contact rho_A, m
  double v_roll = 0;   // m/s, (1)
  double v_slide = 0;  // m/s, (2)
  double ratio = 0;    // v_roll / v_slide (inf where v_slide = 0)
};

// Throws InvalidInput for theta outside [0, 150] deg or invalid parameters.
KneeKinematics knee_kinematics(KneeModel model, double theta, const KneeGeometry& g,
                               double omega);

// Mean of v_roll/v_slide over [theta0, theta1], uniform in theta.
double mean_velocity_ratio(KneeModel model, double theta0, double theta1,
                           const KneeGeometry& g, double omega);

}  // namespace kneering
