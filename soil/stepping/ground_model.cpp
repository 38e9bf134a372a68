#include "stepping/ground_model.h"

#include <algorithm>

#include "boundary/infinite_element.h"
#include "operator/hysteretic_damping_fit.h"

namespace soil {

namespace {

// The weight of the band's frequency f: linear between the loads' spectrum's lines.
double band_weight(const DampingBand& b, double f) {
  const auto& x = b.frequencies;
  if (x.empty()) return 1;
  const auto i = std::upper_bound(x.begin(), x.end(), f) - x.begin();
  if (i == 0) return b.weights.front();
  if (i == static_cast<long>(x.size())) return b.weights.back();
  const double w = (f - x[i - 1]) / (x[i] - x[i - 1]);
  return (1 - w) * b.weights[i - 1] + w * b.weights[i];
}

}  // namespace

ViscoelasticDamping site_damping(const SoilProfile& site, double max_frequency) {
  if (site.damping_model() == DampingModel::hysteretic) {
    const DampingBand& b = site.damping_band();
    return fit_hysteretic(
        site.largest_damping_ratio(), b.low, b.high,
        {.mechanisms = 4, .spread = 4, .weight = [b](double f) { return band_weight(b, f); }});
  }
  ViscoelasticDamping d =
      fit_constant_q(site.largest_damping_ratio(), 1.0, std::max(max_frequency, 2.0));
  if (site.reference_frequency()) d.reference_frequency = *site.reference_frequency();
  return d;
}

namespace {

MaterialAt unrelaxed(const SoilProfile& site, const ViscoelasticDamping& damping) {
  const double largest = site.largest_damping_ratio();
  return [&site, &damping, largest](const Eigen::Vector3d& p) {
    const Material& m = site.at(p.x(), p.y(), -p.z());
    const double scale = largest > 0 ? damping.layer_scale(m.damping_ratio / largest) : 0.0;
    const double factor = damping.active() ? damping.unrelaxed_factor(scale) : 1.0;
    return PointMaterial{factor * m.lame_lambda(), factor * m.shear_modulus(), m.density, scale};
  };
}

}  // namespace

GroundModel::GroundModel(NodalMesh mesh, const SoilProfile& site, double max_frequency,
                         const std::vector<int>& owner, int rank,
                         const PerfectlyMatchedLayer& layer)
    : mesh_(std::move(mesh)),
      site_(site),
      damping_(site_damping(site, max_frequency)),
      stiffness_(mesh_, unrelaxed(site, damping_), owner, rank, layer),
      border_(border_nodes(mesh_, site)),
      layer_(layer),
      owner_(owner),
      rank_(rank) {
  std::vector<char> hanging(mesh_.nodes.size(), 0);
  for (const HangingNode& h : mesh_.hanging) hanging[h.node] = 1;
  // Nodes of the elements the layer leaves plain take none of its mass terms.
  std::vector<char> plain(mesh_.nodes.size(), 0);
  const int q = mesh_.nodes_per_element();
  for (std::size_t e = 0; e < layer_.plain_elements.size(); ++e)
    if (layer_.plain_elements[e])
      for (int p = 0; p < q; ++p) plain[mesh_.element_nodes[e * q + p]] = 1;
  if (layer_.active())
    for (int node : stiffness_.nodes())
      if (const auto p = layer_.at(mesh_.nodes[node]);
          p.inside() && !hanging[node] && !plain[node]) {
        const double w0 = layer_.frequency_shift, e1 = p.damping(), e2 = p.stiffness(),
                     e3 = p.integral();
        if (w0 == 0)
          layer_nodes_.push_back({node, e1, e2, e3});
        else
          layer_nodes_.push_back({node, e1, e2 - w0 * e1, w0 * w0 * e1 - 2 * w0 * e2 + e3,
                                  w0 * w0 * e2 - 2 * w0 * e3, w0 * w0 * e3});
      }
  // Hanging nodes follow their masters (fill_hanging): no unknowns of their own.
  for (int node : mesh_.symmetry_nodes)
    if (!hanging[node]) constrained_dofs_.push_back(3 * node + 1);
  for (const HangingNode& h : mesh_.hanging)
    for (int c = 0; c < 3; ++c) constrained_dofs_.push_back(3 * h.node + c);
  std::sort(constrained_dofs_.begin(), constrained_dofs_.end());
  if (!owner.empty()) {  // this process's border nodes only
    std::vector<char> local(mesh_.nodes.size(), 0);
    for (int node : stiffness_.nodes()) local[node] = 1;
    std::erase_if(border_, [&](const BorderNode& b) { return !local[b.node]; });
  }
  std::vector<Eigen::Triplet<double>> springs;
  for (const BorderNode& b : border_) {
    const Eigen::Matrix3d k = b.stiffness();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) springs.emplace_back(3 * b.node + i, 3 * b.node + j, k(i, j));
  }
  Eigen::SparseMatrix<double> spring_matrix(dofs(), dofs());
  spring_matrix.setFromTriplets(springs.begin(), springs.end());
  if (mesh_.hanging.empty()) {
    far_field_static_ = infinite_elements(mesh_, site) - spring_matrix;
  } else {
    const Eigen::SparseMatrix<double> C =
        constraint_matrix(mesh_.hanging, static_cast<int>(mesh_.nodes.size()));
    far_field_static_ =
        Eigen::SparseMatrix<double>(C.transpose() * infinite_elements(mesh_, site) * C) -
        spring_matrix;
  }
  far_field_static_.makeCompressed();
  for (const BorderNode& b : border_)
    for (int c = 0; c < 3; ++c) border_dofs_.push_back(3L * b.node + c);
}

MaterialAt GroundModel::material() const {
  return unrelaxed(site_, damping_);
}

ElasticOperator GroundModel::part_stiffness(const std::vector<char>& included, bool without_layer,
                                            const std::vector<char>& elastic) const {
  std::vector<int> owner(mesh_.elements());
  for (int e = 0; e < mesh_.elements(); ++e) {
    const int process = owner_.empty() ? 0 : owner_[e];
    owner[e] = included[e] ? process : -2 - process;  // (elastic_operator.h)
  }
  const SoilProfile& site = site_;
  const MaterialAt given = [&site](const Eigen::Vector3d& p) {
    const Material& m = site.at(p.x(), p.y(), -p.z());
    return PointMaterial{m.lame_lambda(), m.shear_modulus(), m.density, 0.0};
  };
  return ElasticOperator(mesh_, unrelaxed(site_, damping_), owner, rank_,
                         without_layer ? PerfectlyMatchedLayer{} : layer_, elastic, given);
}

void GroundModel::add_far_field(const CaseMatrix& x, CaseMatrix& y) const {
  const long rows = static_cast<long>(border_dofs_.size()), k = x.cols();
  const int* start = far_field_static_.outerIndexPtr();
  const int* column = far_field_static_.innerIndexPtr();
  const double* value = far_field_static_.valuePtr();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < rows; ++i) {
    const long row = border_dofs_[i];
    for (long j = 0; j < k; ++j) {
      double sum = 0;
      for (int s = start[row]; s < start[row + 1]; ++s)
        sum += value[s] * x.data()[column[s] * k + j];
      y.data()[row * k + j] += sum;
    }
  }
}

void GroundModel::internal_forces(const CaseMatrix& x, const CaseMatrix* z, CaseMatrix& y,
                                  LayerState* layer) const {
  const long k = x.cols();
  y.resize(x.rows(), k);
  for (long j = 0; j < k; ++j)
    if (layer)
      stiffness_.apply(x.data() + j, z ? z->data() + j : nullptr, y.data() + j, k, *layer,
                       static_cast<int>(j));
    else
      stiffness_.apply(x.data() + j, z ? z->data() + j : nullptr, y.data() + j, k);
#pragma omp parallel for schedule(static)
  for (const BorderNode& b : border_)
    y.middleRows<3>(3 * b.node) += b.stiffness() * x.middleRows<3>(3 * b.node);
}

}  // namespace soil
