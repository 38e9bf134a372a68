#pragma once
// A tyre after Fromm's model, as in the reference study: radial springs around the lower
// circumference (discretised into spokes fixed in the wheel plane), so that the tyre
// envelopes short obstacles, with longitudinal and lateral brush springs in the contact.
//
// Radial: each spoke meets the road at its own distance rho_i; its deflection is
// delta_i = r0 - rho_i. The deflected area A = sum delta_i (r0 - delta_i / 2) dphi is turned
// into an equivalent deflection d_eq, the flat-road deflection with the same area, and the
// normal load is k d_eq + c d_eq' (never pulling). On a flat road, d_eq is the deflection, so
// the vertical stiffness is the nominal k, and the spokes' deflections, hence the contact
// pressure, are parabolic along the contact: delta(x) = d - x^2 / (2 r0). The load is shared
// among the spokes in proportion to delta_i, each pushing along its spoke through the wheel
// centre, so a bump's flank also pushes the wheel back.
//
// Brush: free rolling at the reference speed v0 (the vehicle's); a slip of the centre
// against it gives a longitudinal force from the brush stiffness, saturating at mu N by
// Fromm's parabolic-pressure law F = mu N (1 - (1 - theta)^3), theta = C |slip| / (3 mu N),
// C = 2 c_p a^2; lateral likewise.
#include <memory>
#include <optional>

#include "elements/tyre_contact.h"
#include "force_element.h"
#include "road/road_profile.h"

namespace bumpwave {

struct FrommTyreData {
  double radius;              // unloaded [m]
  double stiffness;           // nominal vertical, on a flat road [N/m]
  double damping;             // [N s/m]
  double width;               // contact width [m]
  double longitudinal_brush;  // brush stiffness per unit area of contact [N/m^2]
  double lateral_brush;       // [N/m^2]
  double friction;            // coefficient mu
  double reference_speed;     // free-rolling speed [m/s]
  int spokes = 81;            // over +-sector
  double sector = 0.75;       // half angle [rad] of the discretised circumference
};

class FrommTyre final : public ForceElement, public TyreContact {
 public:
  FrommTyre(std::string name, FrameRef wheel_centre, FrommTyreData data,
            std::shared_ptr<const RoadProfile> road);
  const std::string& name() const override { return name_; }
  ElementOutput apply(const Kinematics& k, double t, BodyEfforts& efforts) const override;
  ContactPatch contact(const Kinematics& k, double t) const override;

  // On a flat road: the deflected area of deflection d, and its inverse (exact at the table's
  // nodes, linear between), with the slope dA/dd.
  double flat_area(double deflection) const;
  std::pair<double, double> flat_area_and_slope(double deflection) const;
  std::pair<double, double> equivalent_deflection(double area) const;

 private:
  struct Spoke {
    double angle, sin, cos;
  };
  std::string name_;
  FrameRef centre_;
  FrommTyreData data_;
  std::shared_ptr<const RoadProfile> road_;
  std::vector<Spoke> spokes_;
  double dphi_;
  double area_step_ = 0;
  std::vector<double> table_d_, table_slope_;  // at areas i * area_step_

  struct Solution;  // per-spoke geometry of one evaluation
  Solution solve(const FrameKinematics& c) const;
  double spoke_length_to_road(const Spoke& s, const Eigen::Vector3d& centre,
                              std::optional<double> guess_height) const;
  double area_of(const std::vector<double>& signed_deflection, std::vector<double>* gradient) const;
  void build_flat_road_table();
  ContactPatch evaluate(const Kinematics& k, bool with_profile) const;
};

}  // namespace bumpwave
