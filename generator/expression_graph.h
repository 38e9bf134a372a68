#pragma once
// A canonical, hash-consed graph of expressions, independent of GiNaC's internal order.
//
// GiNaC orders the terms of sums and products by hash values that change from run to run,
// and where a sign ends up (-(a+b) or (-a-b)) follows from that order. Nothing printed may
// depend on it, so expressions are rebuilt here in a normal form: sums are flat lists of
// (coefficient, term) with the first term (in an order computed from structure and names
// alone) positive; products are flat lists of factors with equal bases combined and one
// numeric coefficient. Equal subexpressions become one node, the basis of the CSE.
#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace mbsgen {

enum class NodeKind { number, symbol, constant, function, power, mul, add };

struct Node {
  NodeKind kind;
  std::string text;                          // symbol or function name, number literal
  GiNaC::numeric value = 0;                  // number; mul coefficient; add constant term
  std::vector<int> children;                 // arguments, {base, exponent}, factors, terms
  std::vector<GiNaC::numeric> coefficients;  // add: one per term
  std::uint64_t hash = 0;                    // structural, the same on every run and machine
};

class ExpressionGraph {
 public:
  // The node of an expression (added if new).
  int add(const GiNaC::ex& e);
  const Node& node(int id) const { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }

 private:
  struct Scaled {  // value = scale * node; node -1 stands for the number 1
    GiNaC::numeric scale;
    int node;
  };

  std::vector<Node> nodes_;
  std::map<std::string, int> index_;
  std::unordered_map<const GiNaC::basic*, Scaled> memo_;  // speed only: never decides order
  std::vector<GiNaC::ex> alive_;  // keeps memoised GiNaC objects from being freed and reused

  Scaled convert(const GiNaC::ex& e);
  Scaled convert_mul(const GiNaC::ex& e);
  Scaled convert_add(const GiNaC::ex& e);
  Scaled convert_power(const GiNaC::ex& e);
  Scaled make_product(GiNaC::numeric coefficient,
                      const std::vector<std::pair<int, GiNaC::numeric>>& powers);
  int plain(const Scaled& s);
  int number(const GiNaC::numeric& value);
  int intern(Node node);
  bool before(int a, int b) const;
};

}  // namespace mbsgen
