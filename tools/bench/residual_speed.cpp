// Time per evaluation of the FL6's residual (kinematics, gravity, 8 force elements,
// Eq. (1) assembly): the inner loop of every vehicle integration.
#include <fmt/format.h>

#include <chrono>

#include "equations_of_motion.h"
#include "vehicle_model.h"

namespace bumpwave::vehicles {
VehicleDescription fl6_planar();
}

namespace {

void measure(bumpwave::TyreModel tyre, const char* label) {
  using namespace bumpwave;
  const VehicleDescription d = vehicles::fl6_planar();
  const VehicleModel model =
      build_vehicle(d, VehicleSetup{d.model.default_parameters(), nullptr, nullptr, tyre});
  Workspace ws(model);
  const int n = model.free_count();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(n, -0.01), qd = Eigen::VectorXd::Constant(n, 0.1),
                  qdd = Eigen::VectorXd::Constant(n, 0.5), f(n);
  const long evaluations = tyre == TyreModel::fromm ? 100'000 : 2'000'000;
  double checksum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < evaluations; ++i) {
    q[0] = -0.01 + 1e-9 * static_cast<double>(i % 1000);  // defeat any caching of results
    residual(model, ws, 1e-6 * static_cast<double>(i), q, qd, qdd, f);
    checksum += f[0];
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}: {:.1f} ns per residual evaluation, {:.3f} million per second (checksum {:.3g})\n",
             label, 1e9 * seconds / evaluations, evaluations / seconds / 1e6, checksum);
}

}  // namespace

int main() {
  measure(bumpwave::TyreModel::point_contact, "point-contact tyres (bar: under 1 us)");
  measure(bumpwave::TyreModel::fromm, "Fromm tyres in contact on a flat road");
}
