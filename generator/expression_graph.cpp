#include "expression_graph.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace mbsgen {
namespace {

std::uint64_t fnv1a(std::uint64_t h, const std::string& s) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string number_text(const GiNaC::numeric& n) {
  if (!n.is_real()) throw std::runtime_error("complex number in a kinematic expression");
  std::ostringstream s;
  if (n.is_rational()) {
    s << n;  // exact: "3" or "-7/2"
  } else {
    s.precision(17);
    s << n.to_double();
  }
  return s.str();
}

}  // namespace

int ExpressionGraph::add(const GiNaC::ex& e) {
  return plain(convert(e));
}

bool ExpressionGraph::before(int a, int b) const {
  const Node &x = nodes_[a], &y = nodes_[b];
  if (x.kind != y.kind) return x.kind < y.kind;
  if (x.text != y.text) return x.text < y.text;
  if (x.hash != y.hash) return x.hash < y.hash;
  return a < b;  // equal hashes: the same structure, so the same node in practice
}

int ExpressionGraph::intern(Node n) {
  std::string key =
      std::to_string(static_cast<int>(n.kind)) + "|" + n.text + "|" + number_text(n.value) + "|";
  for (int c : n.children) key += std::to_string(nodes_[c].hash) + ":" + std::to_string(c) + ",";
  key += "|";
  for (const auto& c : n.coefficients) key += number_text(c) + ",";
  if (auto it = index_.find(key); it != index_.end()) return it->second;
  // The hash uses children's hashes, never their ids, so it does not depend on the order
  // in which nodes were met.
  std::uint64_t h = 14695981039346656037ull;
  h = fnv1a(h,
            std::to_string(static_cast<int>(n.kind)) + "|" + n.text + "|" + number_text(n.value));
  for (int c : n.children) h = fnv1a(h, std::to_string(nodes_[c].hash));
  for (const auto& c : n.coefficients) h = fnv1a(h, number_text(c));
  n.hash = h;
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size()) - 1;
  index_.emplace(std::move(key), id);
  return id;
}

int ExpressionGraph::number(const GiNaC::numeric& value) {
  return intern(Node{NodeKind::number, number_text(value), value, {}, {}, 0});
}

int ExpressionGraph::plain(const Scaled& s) {
  if (s.node < 0) return number(s.scale);
  if (s.scale == 1) return s.node;
  Node n{NodeKind::mul, "", s.scale, {s.node}, {}, 0};
  if (nodes_[s.node].kind == NodeKind::mul) n.children = nodes_[s.node].children;
  return intern(std::move(n));
}

ExpressionGraph::Scaled ExpressionGraph::convert(const GiNaC::ex& e) {
  const GiNaC::basic* key = &GiNaC::ex_to<GiNaC::basic>(e);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  alive_.push_back(e);
  Scaled result{1, -1};
  if (GiNaC::is_a<GiNaC::numeric>(e)) {
    result = {GiNaC::ex_to<GiNaC::numeric>(e), -1};
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    result.node =
        intern(Node{NodeKind::symbol, GiNaC::ex_to<GiNaC::symbol>(e).get_name(), 0, {}, {}, 0});
  } else if (GiNaC::is_a<GiNaC::constant>(e)) {
    if (!e.is_equal(GiNaC::Pi)) throw std::runtime_error("unsupported constant in an expression");
    result.node = intern(Node{NodeKind::constant, "pi", 0, {}, {}, 0});
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    Node n{NodeKind::function, GiNaC::ex_to<GiNaC::function>(e).get_name(), 0, {}, {}, 0};
    for (std::size_t i = 0; i < e.nops(); ++i) n.children.push_back(add(e.op(i)));
    result.node = intern(std::move(n));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    result = convert_power(e);
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    result = convert_mul(e);
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    result = convert_add(e);
  } else {
    std::ostringstream s;
    s << e;
    throw std::runtime_error("cannot emit expression " + s.str());
  }
  return memo_[key] = result;
}

// A product from its coefficient and (base, integer exponent) pairs; equal bases combine.
ExpressionGraph::Scaled ExpressionGraph::make_product(
    GiNaC::numeric coefficient, const std::vector<std::pair<int, GiNaC::numeric>>& powers) {
  std::map<int, GiNaC::numeric> exponent;
  for (const auto& [base, k] : powers) exponent[base] += k;
  std::vector<int> factors;
  for (const auto& [base, k] : exponent) {
    if (k.is_zero()) continue;
    factors.push_back(k == 1 ? base
                             : intern(Node{NodeKind::power, "", 0, {base, number(k)}, {}, 0}));
  }
  if (factors.empty()) return {coefficient, -1};
  if (factors.size() == 1) return {coefficient, factors.front()};
  std::sort(factors.begin(), factors.end(), [&](int a, int b) { return before(a, b); });
  return {coefficient, intern(Node{NodeKind::mul, "", 1, factors, {}, 0})};
}

ExpressionGraph::Scaled ExpressionGraph::convert_power(const GiNaC::ex& e) {
  const GiNaC::ex exponent = e.op(1);
  const Scaled base = convert(e.op(0));
  if (GiNaC::is_a<GiNaC::numeric>(exponent) &&
      GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer()) {
    const GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(exponent);
    const GiNaC::numeric scale = GiNaC::pow(base.scale, k);
    if (base.node < 0) return {scale, -1};
    std::vector<std::pair<int, GiNaC::numeric>> powers;
    const Node& b = nodes_[base.node];
    if (b.kind == NodeKind::mul) {
      for (int f : b.children) powers.emplace_back(f, k);
    } else if (b.kind == NodeKind::power && nodes_[b.children[1]].kind == NodeKind::number &&
               nodes_[b.children[1]].value.is_integer()) {
      powers.emplace_back(b.children[0], k * nodes_[b.children[1]].value);
    } else {
      powers.emplace_back(base.node, k);
    }
    return make_product(scale, powers);
  }
  return {1, intern(Node{NodeKind::power, "", 0, {plain(base), add(exponent)}, {}, 0})};
}

ExpressionGraph::Scaled ExpressionGraph::convert_mul(const GiNaC::ex& e) {
  GiNaC::numeric coefficient = 1;
  std::vector<std::pair<int, GiNaC::numeric>> powers;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const Scaled s = convert(e.op(i));
    coefficient *= s.scale;
    if (s.node < 0) continue;
    const Node& n = nodes_[s.node];
    if (n.kind == NodeKind::mul) {
      for (int f : n.children) powers.emplace_back(f, 1);
    } else if (n.kind == NodeKind::power && nodes_[n.children[1]].kind == NodeKind::number &&
               nodes_[n.children[1]].value.is_integer()) {
      powers.emplace_back(n.children[0], nodes_[n.children[1]].value);
    } else {
      powers.emplace_back(s.node, 1);
    }
  }
  // Flattened factors may be powers of one base: split them back to (base, exponent).
  return make_product(coefficient, powers);
}

ExpressionGraph::Scaled ExpressionGraph::convert_add(const GiNaC::ex& e) {
  GiNaC::numeric constant = 0;
  std::map<int, GiNaC::numeric> terms;
  for (std::size_t i = 0; i < e.nops(); ++i) {
    const Scaled s = convert(e.op(i));  // for sums, op(i) is a new product: alive_ keeps it
    if (s.node < 0) {
      constant += s.scale;
    } else if (nodes_[s.node].kind == NodeKind::add) {
      const Node& inner = nodes_[s.node];
      constant += s.scale * inner.value;
      for (std::size_t k = 0; k < inner.children.size(); ++k)
        terms[inner.children[k]] += s.scale * inner.coefficients[k];
    } else {
      terms[s.node] += s.scale;
    }
  }
  std::vector<int> order;
  for (const auto& [term, c] : terms)
    if (!c.is_zero()) order.push_back(term);
  if (order.empty()) return {constant, -1};
  if (order.size() == 1 && constant.is_zero()) return {terms[order.front()], order.front()};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return before(a, b); });
  // Sign convention: the first term is positive, so a+b and -a-b share one node.
  const GiNaC::numeric sign = terms[order.front()].is_negative() ? -1 : 1;
  Node n{NodeKind::add, "", sign * constant, order, {}, 0};
  for (int term : order) n.coefficients.push_back(sign * terms[term]);
  return {sign, intern(std::move(n))};
}

}  // namespace mbsgen
