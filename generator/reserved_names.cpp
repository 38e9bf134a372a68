#include "reserved_names.h"

#include <algorithm>
#include <array>
#include <string_view>

#include "expression_syntax.h"

namespace mbsgen {
namespace {

// C++20 keywords, alternative tokens and identifiers with a special meaning.
constexpr std::array<std::string_view, 102> cpp_words = {"alignas",
                                                         "alignof",
                                                         "and",
                                                         "and_eq",
                                                         "asm",
                                                         "atomic_cancel",
                                                         "atomic_commit",
                                                         "atomic_noexcept",
                                                         "auto",
                                                         "bitand",
                                                         "bitor",
                                                         "bool",
                                                         "break",
                                                         "case",
                                                         "catch",
                                                         "char",
                                                         "char8_t",
                                                         "char16_t",
                                                         "char32_t",
                                                         "class",
                                                         "compl",
                                                         "concept",
                                                         "const",
                                                         "consteval",
                                                         "constexpr",
                                                         "constinit",
                                                         "const_cast",
                                                         "continue",
                                                         "co_await",
                                                         "co_return",
                                                         "co_yield",
                                                         "decltype",
                                                         "default",
                                                         "delete",
                                                         "do",
                                                         "double",
                                                         "dynamic_cast",
                                                         "else",
                                                         "enum",
                                                         "explicit",
                                                         "export",
                                                         "extern",
                                                         "false",
                                                         "float",
                                                         "for",
                                                         "friend",
                                                         "goto",
                                                         "if",
                                                         "inline",
                                                         "int",
                                                         "long",
                                                         "mutable",
                                                         "namespace",
                                                         "new",
                                                         "noexcept",
                                                         "not",
                                                         "not_eq",
                                                         "nullptr",
                                                         "operator",
                                                         "or",
                                                         "or_eq",
                                                         "private",
                                                         "protected",
                                                         "public",
                                                         "reflexpr",
                                                         "register",
                                                         "reinterpret_cast",
                                                         "requires",
                                                         "return",
                                                         "short",
                                                         "signed",
                                                         "sizeof",
                                                         "static",
                                                         "static_assert",
                                                         "static_cast",
                                                         "struct",
                                                         "switch",
                                                         "synchronized",
                                                         "template",
                                                         "this",
                                                         "thread_local",
                                                         "throw",
                                                         "true",
                                                         "try",
                                                         "typedef",
                                                         "typeid",
                                                         "typename",
                                                         "union",
                                                         "unsigned",
                                                         "using",
                                                         "virtual",
                                                         "void",
                                                         "volatile",
                                                         "wchar_t",
                                                         "while",
                                                         "xor",
                                                         "xor_eq",
                                                         "final",
                                                         "override",
                                                         "import",
                                                         "module",
                                                         "transaction_safe"};

// Macros in lower case that <array>, <cmath>, <numbers> and Eigen bring (glibc, libstdc++);
// the upper-case ones are covered by the rule on capitals below.
constexpr std::array<std::string_view, 20> lower_case_macros = {
    "alloca",   "assert",         "assert_perror", "errno", "issubnormal", "math_errhandling",
    "offsetof", "sched_priority", "stderr",        "stdin", "stdout",      "strdupa",
    "strndupa", "linux",          "unix",          "i386",  "L_ctermid",   "L_cuserid",
    "L_tmpnam", "P_tmpdir"};
// Prefixes of macro families (SYS_read, be16toh, eigen_assert, ...); M_PI's family apart.
constexpr std::array<std::string_view, 15> macro_prefixes = {
    "SYS_", "ei_",  "eigen_", "vec2d_", "vec4f_", "vec4i_", "htobe",           "htole",
    "be16", "be32", "be64",   "le16",   "le32",   "le64",   "pthread_cleanup_"};

// What the generated code itself names (its tables, functions, namespaces, the time, the
// ground frame, pi, the helper square); temporaries (t_3fa9c2) are checked apart.
constexpr std::array<std::string_view, 20> generated_names = {"t",
                                                              "ground",
                                                              "pi",
                                                              "std",
                                                              "Eigen",
                                                              "bumpwave",
                                                              "square",
                                                              "parameters",
                                                              "coordinates",
                                                              "bodies",
                                                              "points",
                                                              "evaluate",
                                                              "definition",
                                                              "mass_properties",
                                                              "parameter_index",
                                                              "coordinate_index",
                                                              "free_index",
                                                              "body_index",
                                                              "point_index",
                                                              "generated"};

template <std::size_t N>
bool listed(const std::array<std::string_view, N>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// Three or more characters, none a lower-case letter: the C and C++ libraries' macro style
// (EOF, NAN, NULL, INFINITY, HUGE_VAL, INT_MAX, EIGEN_..., E2BIG).
bool macro_style(const std::string& name) {
  return name.size() >= 3 &&
         std::none_of(name.begin(), name.end(), [](char c) { return c >= 'a' && c <= 'z'; });
}

// <cmath>'s constants: M_PI, M_E, M_LN2, M_1_PI, M_SQRT2, and their f, l, f128 variants.
bool math_constant(const std::string& name) {
  return name.size() > 2 && name.starts_with("M_") &&
         ((name[2] >= 'A' && name[2] <= 'Z') || (name[2] >= '0' && name[2] <= '9'));
}

// Temporaries: t_ and hexadecimal digits (t_3fa9c2, t_3fa9c2_2); t1, t2, ... of old.
bool temporary(const std::string& name) {
  const bool numbered = name.size() > 1 && name[0] == 't' &&
                        name.find_first_not_of("0123456789", 1) == std::string::npos;
  const bool hashed = name.size() > 2 && name.starts_with("t_") &&
                      name.find_first_not_of("0123456789abcdef_", 2) == std::string::npos;
  return numbered || hashed;
}

}  // namespace

std::string reserved_because(const std::string& name) {
  if (listed(cpp_words, name)) return "is a C++ keyword";
  if (listed(generated_names, name) || temporary(name)) return "is a name the generated code uses";
  if (function_arity(name)) return "is a function of the expression syntax";
  if (name.front() == '_' || name.back() == '_' || name.find("__") != std::string::npos)
    return "begins or ends with '_' or holds '__' (kept for the generated code and the compiler)";
  if (macro_style(name))
    return "is in the style of C macros (three or more characters without a lower-case letter: "
           "EOF, NAN, INT_MAX); write it with a lower-case letter";
  if (listed(lower_case_macros, name) || math_constant(name)) return "is a macro of the C library";
  for (std::string_view p : macro_prefixes)
    if (name.starts_with(p))
      return "begins like a family of library macros ('" + std::string(p) + "')";
  return {};
}

}  // namespace mbsgen
