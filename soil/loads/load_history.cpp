#include "loads/load_history.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "io/csv_file.h"
#include "io/load_format.h"

namespace soil {
namespace {

const auto& columns = bumpwave::load_format::columns;  // shared with the writer

}  // namespace

double LoadHistory::reach_from(double x, double y, double t_end) const {
  double r = 0;
  for (const auto& t : tyres)
    for (std::size_t k = 0; k < times.size() && (k == 0 || times[k - 1] < t_end); ++k) {
      const ContactSample& s = t.samples[k];
      r = std::max(r, std::hypot(std::abs(s.x - x) + s.a, std::abs(s.y - y) + s.b));
    }
  return r;
}

std::array<double, 2> LoadHistory::x_range(double t_end) const {
  std::array<double, 2> range{tyres.at(0).samples.at(0).x, tyres.at(0).samples.at(0).x};
  for (const auto& t : tyres)
    for (std::size_t k = 0; k < times.size() && (k == 0 || times[k - 1] < t_end); ++k)
      range = {std::min(range[0], t.samples[k].x), std::max(range[1], t.samples[k].x)};
  return range;
}

std::vector<std::array<double, 2>> LoadHistory::lateral_bands(double t_end) const {
  std::vector<std::array<double, 2>> bands;
  for (const auto& t : tyres) {
    std::array<double, 2> band{1e300, -1e300};
    for (std::size_t k = 0; k < times.size() && (k == 0 || times[k - 1] < t_end); ++k) {
      const ContactSample& s = t.samples[k];
      band = {std::min(band[0], s.y - s.b), std::max(band[1], s.y + s.b)};
    }
    bands.push_back(band);
  }
  return bands;
}

bool LoadHistory::symmetric_about(double y0) const {
  auto same = [](double p, double q) {
    return std::abs(p - q) <= 1e-9 * (1 + std::abs(p) + std::abs(q));
  };
  std::vector<bool> paired(tyres.size(), false);
  for (std::size_t i = 0; i < tyres.size(); ++i) {
    if (paired[i]) continue;
    bool found = false;
    for (std::size_t j = i; j < tyres.size() && !found; ++j) {
      if (paired[j]) continue;
      bool mirror = true;
      for (std::size_t k = 0; k < times.size() && mirror; ++k) {
        const ContactSample &a = tyres[i].samples[k], &b = tyres[j].samples[k];
        mirror = same(a.x, b.x) && same(a.y - y0, y0 - b.y) && same(a.fz, b.fz) &&
                 same(a.fx, b.fx) && same(a.fy, -b.fy) && same(a.a, b.a) && same(a.b, b.b);
      }
      if (mirror) paired[i] = paired[j] = found = true;
    }
    if (!found) return false;
  }
  return true;
}

namespace {

// "# bumpwave load file, format N": this soilfe reads format 1 (files without the line too).
void check_format_version(const std::string& line, const std::string& path, int number) {
  const std::string tag(bumpwave::load_format::tag);
  const auto at = line.find(tag);
  if (at == std::string::npos) return;
  const std::string version =
      line.substr(at + tag.size(), line.find_first_of(" (", at + tag.size()) - (at + tag.size()));
  if (version != std::to_string(bumpwave::load_format::version))
    throw std::invalid_argument(
        fmt::format("{}:{}: load file format '{}' is unknown (this soilfe reads format 1)", path,
                    number, version));
}

// A row's physical sense: a named tyre, a pressing (not pulling) vertical force within any
// vehicle's, and a contact patch while it presses.
void check_row(const std::string& wheel, const double (&v)[9], const std::string& path,
               int number) {
  constexpr double max_force = 1e7;  // N: 1000 t on one tyre
  if (wheel.empty())
    throw std::invalid_argument(fmt::format("{}:{}: wheel: the name is empty", path, number));
  if (v[4] < 0)
    throw std::invalid_argument(fmt::format(
        "{}:{}: fz = {} N: must not be negative (fz > 0 presses the road; a tyre cannot pull it)",
        path, number, v[4]));
  for (int i : {4, 5, 6})
    if (std::abs(v[i]) > max_force)
      throw std::invalid_argument(
          fmt::format("{}:{}: {} = {:.3g} N: beyond {:.0e} N (1000 t on "
                      "one tyre)",
                      path, number, columns[i], v[i], max_force));
  if (v[7] < 0 || v[8] < 0)
    throw std::invalid_argument(
        fmt::format("{}:{}: contact half-lengths must not be negative", path, number));
  if (v[4] > 0 && (v[7] == 0 || v[8] == 0))
    throw std::invalid_argument(fmt::format(
        "{}:{}: {} = 0 m while the tyre presses (fz = {} N): a patch needs a length and width",
        path, number, v[7] == 0 ? "a" : "b", v[4]));
}

}  // namespace

void LoadHistory::check_covers(double duration, const std::string& path) const {
  const double spacing = times.size() > 1 ? times[1] - times[0] : 0;
  if (times.front() > 1e-9 * (1 + duration))
    throw std::invalid_argument(fmt::format(
        "{}: the loads start at t = {} s; the soil run starts at 0 (the vehicle's t = 0)", path,
        times.front()));
  if (times.back() < duration - 0.5 * spacing)
    throw std::invalid_argument(fmt::format(
        "{}: the loads end at t = {} s, before the run's time.duration = {} s (shorten the run or "
        "simulate the vehicle longer)",
        path, times.back(), duration));
}

LoadHistory read_load_history(const std::string& path) {
  bumpwave::CsvReader in(path, "load file");
  LoadHistory h;
  std::size_t tyre_in_sample = 0;
  auto comment = [&](const std::string& text, int number) {
    check_format_version(text, path, number);
    h.header.push_back(text);
  };
  bool header_checked = false;
  while (in.next(comment)) {
    if (!header_checked) {
      const auto& names = in.names();
      const std::string at = fmt::format("{}:{}", path, in.header_line());
      if (names.size() != columns.size())
        throw std::invalid_argument(at + ": expected the columns t,wheel,x,y,fz,fx,fy,a,b");
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (names[i] != columns[i])
          throw std::invalid_argument(
              fmt::format("{}: column {} is '{}', expected '{}'", at, i + 1, names[i], columns[i]));
      header_checked = true;
    }
    const std::vector<std::string>& f = in.fields();
    const int number = in.line();
    if (f.size() != 9)
      throw std::invalid_argument(
          fmt::format("{}:{}: expected 9 fields, got {}", path, number, f.size()));
    double v[9] = {};
    for (std::size_t i = 0; i < 9; ++i)
      if (i != 1) v[i] = in.number(i);
    check_row(f[1], v, path, number);
    // A new sample starts when the first tyre's name comes round again.
    if (h.times.empty() ||
        (!h.tyres.empty() && f[1] == h.tyres.front().name && tyre_in_sample > 0)) {
      if (!h.times.empty()) {
        if (tyre_in_sample != h.tyres.size())
          throw std::invalid_argument(fmt::format("{}:{}: the sample at t = {} lacks some tyres",
                                                  path, number, h.times.back()));
        if (!(v[0] > h.times.back()))
          throw std::invalid_argument(
              fmt::format("{}:{}: time {} does not follow {} (times must increase)", path, number,
                          v[0], h.times.back()));
      }
      h.times.push_back(v[0]);
      tyre_in_sample = 0;
    } else if (v[0] != h.times.back()) {
      throw std::invalid_argument(fmt::format(
          "{}:{}: time {} within the sample at t = {} (rows of one sample must share their time)",
          path, number, v[0], h.times.back()));
    }
    if (h.times.size() == 1) {
      h.tyres.push_back({f[1], {}});
    } else if (tyre_in_sample >= h.tyres.size() || h.tyres[tyre_in_sample].name != f[1]) {
      throw std::invalid_argument(
          fmt::format("{}:{}: tyre '{}' out of the order of the first sample", path, number, f[1]));
    }
    h.tyres[tyre_in_sample].samples.push_back({v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
    ++tyre_in_sample;
  }
  if (h.times.size() < 2)
    throw std::invalid_argument(path + ": no load samples (need at least two)");
  if (tyre_in_sample != h.tyres.size())
    throw std::invalid_argument(fmt::format("{}: the last sample lacks some tyres", path));
  return h;
}

}  // namespace soil
