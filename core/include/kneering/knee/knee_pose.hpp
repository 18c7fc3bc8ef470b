#pragma once
// The femur on the tibial plateau in the sagittal plane (MODEL.md §3), for
// drawing the knee close-up: the condyle's contour, its pose at a flexion
// theta, the traces of the contact point and the instantaneous centre of
// rotation. Plateau frame, m: x along the plateau, anterior, measured from
// the IPTC (so the contact sits at x = KneeKinematics::contact); y up, out
// of the tibia. The femur rotates counter-clockwise by theta and rolls back
// (toward -x) while it slides forward.
#include <Eigen/Core>
#include <vector>

#include "kneering/knee/knee_kinematics.hpp"

namespace kneering {

// Condyle frame, m, fixed to the femur: origin at the initial contact point
// C_i, axes as the plateau frame at theta = 0 (x anterior, y along the femur
// toward the hip). The point whose outward normal has turned by phi from the
// initial (0, -1) toward posterior, n(phi) = (-sin phi, -cos phi):
//  - ellipse (Models 2, 3): centre (0, b_e), semi-axes a along x, b_e along y;
//  - two circles (Model 1): r2 about (0, r2) for phi < theta_t, then r1 about
//    the centre that makes the arcs tangent at phi = theta_t;
//  - pin: a circle of radius b_e about (0, b_e), the pin's axis.
Eigen::Vector2d condyle_point(KneeModel model, double phi, const KneeGeometry& g);
// The femur's long axis passes through this point (the ellipse's centre, the
// extension circle's centre, the pin) along +y in the condyle frame.
Eigen::Vector2d condyle_axis_point(KneeModel model, const KneeGeometry& g);

struct KneePose {
  double theta = 0;                 // rad
  Eigen::Matrix2d rotation;         // condyle frame -> plateau frame: R(theta), CCW
  Eigen::Vector2d translation;      // plateau = rotation * condyle + translation
  Eigen::Vector2d contact;          // C, on the plateau: (KneeKinematics::contact, 0)
  Eigen::Vector2d initial_contact;  // C_i (a point of the femur) now, plateau frame
  Eigen::Vector2d icr;              // instantaneous centre of rotation of the femur
  KneeKinematics kinematics;        // the row of knee_kinematics at theta
  Eigen::Vector2d to_plateau(const Eigen::Vector2d& condyle) const { return rotation * condyle + translation; }
};

// The pose at theta: the condyle touches the plateau at C with the contact
// point of normal angle theta (the pin turns about its fixed axis above x0).
// The ICR lies on the normal through C at the height v_slide / omega =
// ds_slide/dtheta (the femur's material point at C moves at v_slide; pure
// rolling puts it at C), and at the pin's axis for the pin. Throws
// InvalidInput as knee_kinematics does. omega only scales the velocities.
KneePose knee_pose(KneeModel model, double theta, const KneeGeometry& g, double omega);

// Trace of the contact on the condyle from 0 to theta (condyle frame, n + 1
// points, phi uniform): its length is s_roll (none for the pin: one point).
std::vector<Eigen::Vector2d> condyle_trace(KneeModel model, double theta, const KneeGeometry& g, int n = 240);

}  // namespace kneering
