#include "transfer/road_strip.h"

#include <algorithm>

namespace soil {
namespace {

struct Rectangle {
  double x0, x1, y0, y1;
};

// A patch is at least 2 cm each way (moving_loads.cpp); its edge may also touch a face.
constexpr double margin = 0.05;

std::vector<Rectangle> footprint(const std::vector<LoadHistory>& loads,
                                 const std::vector<double>& ends) {
  std::vector<Rectangle> rectangles;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    const LoadHistory& h = loads[i];
    const double t_end = ends.at(i);
    double half_length = 0.02;
    for (const TyreHistory& t : h.tyres)
      for (const ContactSample& s : t.samples) half_length = std::max(half_length, s.a);
    const auto [x0, x1] = h.x_range(t_end);
    for (const auto& [y0, y1] : h.lateral_bands(t_end))
      rectangles.push_back(
          {x0 - half_length - margin, x1 + half_length + margin, y0 - margin, y1 + margin});
  }
  return rectangles;
}

}  // namespace

std::vector<int> road_strip_nodes(const NodalMesh& mesh, const std::vector<LoadHistory>& loads,
                                  const std::vector<double>& t_end) {
  const std::vector<Rectangle> rectangles = footprint(loads, t_end);
  std::vector<char> in_strip(mesh.nodes.size(), 0);
  for (std::size_t f = 0; f < mesh.hex.surface.size(); ++f) {
    const auto& corner = mesh.hex.surface[f].corner;
    Rectangle box{corner[0].x(), corner[0].x(), corner[0].y(), corner[0].y()};
    for (const auto& c : corner)
      box = {std::min(box.x0, c.x()), std::max(box.x1, c.x()), std::min(box.y0, c.y()),
             std::max(box.y1, c.y())};
    const bool meets = std::any_of(rectangles.begin(), rectangles.end(), [&](const Rectangle& r) {
      return box.x0 <= r.x1 && r.x0 <= box.x1 && box.y0 <= r.y1 && r.y0 <= box.y1;
    });
    if (meets)
      for (int node : mesh.surface_nodes[f]) in_strip[node] = 1;
  }
  std::vector<int> nodes;
  for (std::size_t n = 0; n < in_strip.size(); ++n)
    if (in_strip[n]) nodes.push_back(static_cast<int>(n));
  return nodes;
}

}  // namespace soil
