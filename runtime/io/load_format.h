#pragma once
// The load file's format (docs/load-format.md), defined once for its writer (the vehicle
// solvers' ContactLoadFile) and its reader (soilfe's LoadHistory): the tag and version of the
// first line, the columns of the header row, and what their units are.
#include <array>
#include <string_view>

namespace bumpwave::load_format {

inline constexpr std::string_view tag = "bumpwave load file, format ";
inline constexpr int version = 1;
inline constexpr std::array<std::string_view, 9> columns = {"t",  "wheel", "x", "y", "fz",
                                                            "fx", "fy",    "a", "b"};
inline constexpr std::string_view units =
    "t [s], x y [m] contact centre in ground axes, fz fx fy [N] forces on the road in ground "
    "axes (fz > 0 presses down), a b [m] contact half-length and half-width";

}  // namespace bumpwave::load_format
