// Every generated model, on random states, against finite differences of itself along a
// trajectory: velocities are the rate of positions, accelerations the rate of velocities,
// w is the axial vector of Rdot R^T, wd the rate of w, and the partial contributions are
// the derivatives of v and w with respect to the free rates (and of p with respect to q).
#include <catch2/catch.hpp>
#include <random>

#include "all_models.h"

namespace {

using bumpwave::FrameKinematics;
using bumpwave::Kinematics;
using bumpwave::ModelDefinition;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

struct State {
  VectorXd q, qd, qdd;
  double t;
};

// The state after time h along q(t) = q0 + qd0 h + qdd0 h^2/2.
State along(const State& s, double h) {
  return {s.q + s.qd * h + 0.5 * s.qdd * h * h, s.qd + s.qdd * h, s.qdd, s.t + h};
}

Kinematics evaluate(const ModelDefinition& m, const State& s) {
  Kinematics k = m.make_kinematics();
  m.evaluate(s.q, s.qd, s.qdd, s.t, m.default_parameters(), k);
  return k;
}

// All frames of a model, bodies then points, with their names.
std::vector<std::pair<std::string, const FrameKinematics*>> frames(const ModelDefinition& m,
                                                                   const Kinematics& k) {
  std::vector<std::pair<std::string, const FrameKinematics*>> f;
  for (std::size_t i = 0; i < k.bodies.size(); ++i) f.emplace_back(m.bodies[i].name, &k.bodies[i]);
  for (std::size_t i = 0; i < k.points.size(); ++i) f.emplace_back(m.points[i].name, &k.points[i]);
  return f;
}

Vector3d axial(const Matrix3d& skew) {
  return {0.5 * (skew(2, 1) - skew(1, 2)), 0.5 * (skew(0, 2) - skew(2, 0)),
          0.5 * (skew(1, 0) - skew(0, 1))};
}

// Central differences have error h^2 |f'''| / 6 + eps |f| / h; with h = 1e-5 both stay far
// below this tolerance for states of order one.
constexpr double h = 1e-5;
constexpr double tolerance = 1e-6;

void require_close(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected,
                   const std::string& what) {
  const double error = (actual - expected).cwiseAbs().maxCoeff();
  INFO(what << "\nactual:\n" << actual << "\nexpected:\n" << expected);
  CHECK(error <= tolerance * (1.0 + expected.cwiseAbs().maxCoeff()));
}

State random_state(const ModelDefinition& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = m.free_count();
  State s{VectorXd(n), VectorXd(n), VectorXd(n), 0.5 + 0.5 * u(rng)};
  for (int i = 0; i < n; ++i) s.q[i] = u(rng), s.qd[i] = u(rng), s.qdd[i] = u(rng);
  return s;
}

}  // namespace

TEST_CASE("kinematics of every model agree with finite differences") {
  std::mt19937 rng(20261213);
  for (const ModelDefinition* m : all_models()) {
    for (int sample = 0; sample < 4; ++sample) {
      const State s = random_state(*m, rng);
      const Kinematics k0 = evaluate(*m, s), kp = evaluate(*m, along(s, h)),
                       km = evaluate(*m, along(s, -h));
      const auto f0 = frames(*m, k0), fp = frames(*m, kp), fm = frames(*m, km);
      for (std::size_t i = 0; i < f0.size(); ++i) {
        const std::string where = std::string(m->name) + " " + f0[i].first;
        const FrameKinematics &c = *f0[i].second, &p = *fp[i].second, &n = *fm[i].second;
        require_close(c.R.transpose() * c.R, Matrix3d::Identity(), where + ": R orthonormal");
        CHECK(c.R.determinant() == Approx(1.0));
        require_close(c.v, (p.p - n.p) / (2 * h), where + ": v = dp/dt");
        require_close(c.a, (p.v - n.v) / (2 * h), where + ": a = dv/dt");
        require_close(c.w, axial((p.R - n.R) / (2 * h) * c.R.transpose()),
                      where + ": w from Rdot R^T");
        require_close(c.wd, (p.w - n.w) / (2 * h), where + ": wd = dw/dt");
      }
      require_close(k0.qd, (kp.q - km.q) / (2 * h), std::string(m->name) + ": coordinate rates");
      require_close(k0.qdd, (kp.qd - km.qd) / (2 * h),
                    std::string(m->name) + ": coordinate accelerations");
    }
  }
}

TEST_CASE("partial contributions are dv/dqd_j, dw/dqd_j and dp/dq_j") {
  std::mt19937 rng(7);
  for (const ModelDefinition* m : all_models()) {
    const State s = random_state(*m, rng);
    const Kinematics k0 = evaluate(*m, s);
    const auto f0 = frames(*m, k0);
    for (int j = 0; j < m->free_count(); ++j) {
      State rate_up = s, rate_down = s, q_up = s, q_down = s;
      rate_up.qd[j] += h, rate_down.qd[j] -= h;
      q_up.q[j] += h, q_down.q[j] -= h;
      const Kinematics ru = evaluate(*m, rate_up), rd = evaluate(*m, rate_down),
                       qu = evaluate(*m, q_up), qd = evaluate(*m, q_down);
      const auto fru = frames(*m, ru), frd = frames(*m, rd), fqu = frames(*m, qu),
                 fqd = frames(*m, qd);
      for (std::size_t i = 0; i < f0.size(); ++i) {
        const std::string where =
            std::string(m->name) + " " + f0[i].first + " column " + std::to_string(j);
        const FrameKinematics& c = *f0[i].second;
        require_close(c.d.col(j), (fru[i].second->v - frd[i].second->v) / (2 * h),
                      where + ": d = dv/dqd");
        require_close(c.th.col(j), (fru[i].second->w - frd[i].second->w) / (2 * h),
                      where + ": th = dw/dqd");
        require_close(c.d.col(j), (fqu[i].second->p - fqd[i].second->p) / (2 * h),
                      where + ": d = dp/dq");
      }
    }
  }
}

TEST_CASE("velocities are the partial contributions times the rates plus the explicit part") {
  // v = sum_j d_j qd_j + v_t, where v_t, the part from prescribed motion, does not depend
  // on the free rates: so v(qd) - d qd must be the same for any qd.
  std::mt19937 rng(11);
  for (const ModelDefinition* m : all_models()) {
    State s = random_state(*m, rng), other = s;
    other.qd = VectorXd::Random(m->free_count());
    const Kinematics a = evaluate(*m, s), b = evaluate(*m, other);
    for (std::size_t i = 0; i < a.bodies.size(); ++i) {
      const auto &ka = a.bodies[i], &kb = b.bodies[i];
      INFO(m->name << " body " << m->bodies[i].name);
      require_close(ka.v - ka.d * s.qd, kb.v - kb.d * other.qd, "explicit part of v");
      require_close(ka.w - ka.th * s.qd, kb.w - kb.th * other.qd, "explicit part of w");
    }
  }
}
