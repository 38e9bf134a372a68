#pragma once
// Checks an expression's syntax and names before GiNaC's parser sees it. GiNaC's parser
// reports neither line nor column, so this pass exists to point at the offending character.
#include <functional>
#include <optional>
#include <string>

#include "model.h"

namespace mbsgen {

// Functions the model format accepts, with their arity. All are smooth where they are
// defined, so the generator can differentiate them.
std::optional<int> function_arity(const std::string& name);

// For a symbol name, returns an empty string if it may appear here, else the reason why not.
using SymbolPolicy = std::function<std::string(const std::string& name)>;

// Throws ModelError at the offending character: syntax errors, unknown functions, wrong
// argument counts, and every symbol that `policy` refuses.
void check_expression_syntax(const ExpressionText& expression, const SymbolPolicy& policy);

}  // namespace mbsgen
