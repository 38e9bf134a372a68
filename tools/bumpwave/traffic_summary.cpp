#include "traffic_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>

#include "gnuplot_png.h"
#include "io/atomic_output_file.h"
#include "io/csv_file.h"
#include "population_statistics.h"
#include "processes.h"
#include "vibration_dose.h"

namespace bumpwave::driver {
namespace {

namespace fs = std::filesystem;

constexpr std::array<double, 4> shares = {0.50, 0.90, 0.95, 0.99};

// One receiver's result of one vehicle run.
struct RunResult {
  double distance = 0, ppv = 0, ppv_z = 0;  // [m], [m/s]
  std::array<double, 3> vdv{};              // per axis x, y, z [m/s^1.75]
  double governing_vdv() const { return std::max({vdv[0], vdv[1], vdv[2]}); }
};

// A run's receivers, in soilfe's order: PPV from ppv.csv, the dose from receivers.csv.
std::vector<RunResult> read_run(const fs::path& soil) {
  std::vector<RunResult> results;
  CsvReader ppv((soil / "ppv.csv").string(), "PPV file");
  std::size_t distance = 0, total = 0, z = 0;
  for (bool first = true; ppv.next(); first = false) {
    if (first)
      distance = ppv.column("distance_m"), total = ppv.column("ppv_m_s"),
      z = ppv.column("ppv_z_m_s");
    results.push_back({ppv.number(distance), ppv.number(total), ppv.number(z), 0});
  }
  const CsvTable histories = read_csv_table((soil / "receivers.csv").string());
  const std::size_t t = histories.column("t_s"), id = histories.column("receiver");
  const std::size_t v[3] = {histories.column("vx_m_s"), histories.column("vy_m_s"),
                            histories.column("vz_m_s")};
  std::vector<std::array<std::vector<double>, 3>> velocity(results.size());
  std::vector<double> times;
  for (std::size_t row = 0; row < histories.rows.size(); ++row) {
    const auto k = static_cast<std::size_t>(histories.number(row, id));
    if (k >= results.size())
      throw std::invalid_argument(
          fmt::format("{}: receiver {} is not in ppv.csv beside it", histories.path, k));
    for (int c = 0; c < 3; ++c) velocity[k][c].push_back(histories.number(row, v[c]));
    if (k == 0) times.push_back(histories.number(row, t));
  }
  const double dt = times.size() > 1 ? times[1] - times[0] : 1e-3;
  for (std::size_t k = 0; k < results.size(); ++k)
    for (int c = 0; c < 3; ++c)
      results[k].vdv[c] = report::vibration_dose(
          velocity[k][c], dt,
          c == 2 ? report::Weighting::wb_vertical : report::Weighting::wd_horizontal);
  return results;
}

struct Gathered {
  std::map<std::string, std::vector<RunResult>> runs;
  std::vector<double> distances;  // the receivers', in soilfe's order
};

Gathered gather(const std::vector<Passage>& passages, const fs::path& out) {
  Gathered g;
  for (const Passage& p : passages)
    if (!g.runs.count(p.run)) g.runs[p.run] = read_run(out / "soil" / p.run);
  for (const RunResult& r : g.runs.begin()->second) g.distances.push_back(r.distance);
  return g;
}

// Every passage's PPV [mm/s] at receiver k, in the order drawn.
std::vector<double> ppv_at(const std::vector<Passage>& passages, const Gathered& g, std::size_t k) {
  std::vector<double> ppv;
  for (const Passage& p : passages) ppv.push_back(1e3 * g.runs.at(p.run)[k].ppv);
  return ppv;
}

// The axis whose period dose is the largest at receiver k (the sums of the passages' VDV^4).
int governing_axis(const std::vector<Passage>& passages, const Gathered& g, std::size_t k) {
  std::array<double, 3> sum{};
  for (const Passage& p : passages)
    for (int c = 0; c < 3; ++c) sum[c] += std::pow(g.runs.at(p.run)[k].vdv[c], 4);
  return static_cast<int>(std::max_element(sum.begin(), sum.end()) - sum.begin());
}

// BS 6472-1 Table 1, residential buildings: the range a period's VDV falls in.
std::string bs6472_range(double vdv, bool night) {
  const double low = night ? report::vdv_night_low : report::vdv_day_low;
  if (vdv < low) return "below the range of low probability of adverse comment";
  if (vdv < 2 * low) return "low probability of adverse comment";
  if (vdv < 4 * low) return "adverse comment possible";
  return "adverse comment probable";
}

void write_tables(const std::vector<Passage>& passages, const Gathered& g,
                  AtomicOutputFile& per_passage, AtomicOutputFile& percentiles) {
  per_passage.stream()
      << "passage,vehicle,speed_kmh,bump,run,receiver,distance_m,ppv_mm_s,ppv_z_mm_s,vdv_m_s175\n";
  for (const Passage& p : passages) {
    const std::vector<RunResult>& r = g.runs.at(p.run);
    for (std::size_t k = 0; k < r.size(); ++k)
      per_passage.stream() << fmt::format("{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4e}\n", p.number,
                                          p.vehicle, p.speed_kmh, p.bump_name, p.run, k,
                                          r[k].distance, 1e3 * r[k].ppv, 1e3 * r[k].ppv_z,
                                          r[k].governing_vdv());
  }
  percentiles.stream() << "receiver,distance_m,ppv50_mm_s,ppv90_mm_s,ppv95_mm_s,ppv99_mm_s,"
                          "ppv_max_mm_s\n";
  for (std::size_t k = 0; k < g.distances.size(); ++k) {
    const std::vector<double> ppv = ppv_at(passages, g, k);
    percentiles.stream() << fmt::format("{},{}", k, g.distances[k]);
    for (const double s : shares)
      percentiles.stream() << fmt::format(",{:.4f}", report::percentile(ppv, s));
    percentiles.stream() << fmt::format(",{:.4f}\n", report::percentile(ppv, 1));
  }
}

void write_population(std::ostream& md, const std::vector<Passage>& passages,
                      const Population& population) {
  md << "## The population\n\n| vehicle | share given | passages drawn | speeds drawn [km/h] |\n"
        "|---|---|---|---|\n";
  double total = 0;
  for (const VehicleShare& v : population.vehicles) total += v.share;
  for (const VehicleShare& v : population.vehicles) {
    int count = 0, slowest = 1000, fastest = 0;
    for (const Passage& p : passages)
      if (p.vehicle == v.vehicle)
        ++count, slowest = std::min(slowest, p.speed_kmh), fastest = std::max(fastest, p.speed_kmh);
    md << fmt::format("| {} | {:.1f} % | {} | {} |\n", v.vehicle, 100 * v.share / total, count,
                      count ? fmt::format("{}-{}", slowest, fastest) : "-");
  }
  md << "\nBumps: ";
  for (const BumpShare& b : population.bumps) md << fmt::format("`{}` ({}), ", b.bump, b.name);
  md << "\nroughness: ";
  if (population.roughness.empty()) md << "none (smooth roads)";
  for (const RoughnessShare& r : population.roughness)
    md << (r.iso_class ? fmt::format("ISO 8608 class {} ({} seeds), ", r.iso_class, r.seeds.size())
                       : std::string("smooth, "));
  if (!population.roughness.empty())
    md << fmt::format("from x = {} m over {} m", population.rough_from, population.rough_length);
  md << ".\n\n";
}

void write_percentiles(std::ostream& md, const std::vector<Passage>& passages, const Gathered& g) {
  md << "## PPV of the passages\n\nPeak of the velocity vector [mm/s] that 50, 90, 95 and 99 % "
        "of the passages do not exceed (linear between the sorted passages), and the largest.\n\n"
        "| from the centre line [m] | 50 % | 90 % | 95 % | 99 % | largest "
        "|\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < g.distances.size(); ++k) {
    const std::vector<double> ppv = ppv_at(passages, g, k);
    md << fmt::format("| {:g} |", g.distances[k]);
    for (const double s : shares) md << fmt::format(" {:.3f} |", report::percentile(ppv, s));
    md << fmt::format(" {:.3f} |\n", report::percentile(ppv, 1));
  }
  md << "\n![Share of passages above a PPV](ppv_exceedance.png)\n\n";
}

void write_dose(std::ostream& md, const std::vector<Passage>& passages, const Gathered& g,
                const Population& population) {
  md << "## Vibration dose (BS 6472-1)\n\n";
  if (population.day_passages == 0 && population.night_passages == 0) {
    md << "No passages per day or night given (traffic.day, traffic.night): no dose.\n\n";
    return;
  }
  md << fmt::format(
      "The day's {:g} passages (16 h) and the night's {:g} (8 h) drawn like these {}: on each "
      "axis VDV = (n / N sum of each passage's VDV^4)^(1/4) (W_b vertical, W_d horizontal), the "
      "largest axis given; free field, a building's floors may amplify it.\n\n"
      "| from the centre line [m] | VDV day [m/s^1.75] | | VDV night | |\n|---|---|---|---|---|\n",
      population.day_passages, population.night_passages, passages.size());
  for (std::size_t k = 0; k < g.distances.size(); ++k) {
    const int axis = governing_axis(passages, g, k);
    std::vector<double> vdv;
    for (const Passage& p : passages) vdv.push_back(g.runs.at(p.run)[k].vdv[axis]);
    const double day = report::period_dose(vdv, population.day_passages),
                 night = report::period_dose(vdv, population.night_passages);
    md << fmt::format("| {:g} | {:.3g} | {} | {:.3g} | {} |\n", g.distances[k], day,
                      bs6472_range(day, false), night, bs6472_range(night, true));
  }
  md << "\n";
}

// At the nearest receiver: the passages with the largest doses and each vehicle's share.
void write_governing(std::ostream& md, const std::vector<Passage>& passages, const Gathered& g) {
  const std::size_t k = static_cast<std::size_t>(
      std::min_element(g.distances.begin(), g.distances.end()) - g.distances.begin());
  const int axis = governing_axis(passages, g, k);
  double total = 0;
  std::map<std::string, std::pair<double, int>> by_vehicle;  // dose^4, passages
  for (const Passage& p : passages) {
    const double d4 = std::pow(g.runs.at(p.run)[k].vdv[axis], 4);
    total += d4, by_vehicle[p.vehicle].first += d4, ++by_vehicle[p.vehicle].second;
  }
  md << fmt::format(
      "## What governs, at {:g} m\n\n| vehicle | share of the passages | share of "
      "the dose (VDV^4 on the {} axis) |\n|---|---|---|\n",
      g.distances[k], "xyz"[axis]);
  for (const auto& [vehicle, v] : by_vehicle)
    md << fmt::format("| {} | {:.1f} % | {:.1f} % |\n", vehicle,
                      100.0 * v.second / static_cast<double>(passages.size()),
                      total > 0 ? 100 * v.first / total : 0);
  std::vector<const Passage*> order;
  for (const Passage& p : passages) order.push_back(&p);
  std::stable_sort(order.begin(), order.end(), [&](const Passage* a, const Passage* b) {
    return g.runs.at(a->run)[k].ppv > g.runs.at(b->run)[k].ppv;
  });
  md << "\nThe passages with the largest PPV (their vehicle runs in runs/, soil results in "
        "soil/):\n\n| passage | vehicle | speed [km/h] | bump | road | PPV [mm/s] | VDV "
        "[m/s^1.75] |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < std::min<std::size_t>(10, order.size()); ++i) {
    const Passage& p = *order[i];
    const RunResult& r = g.runs.at(p.run)[k];
    md << fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3g} |\n", p.number, p.vehicle,
                      p.speed_kmh, p.bump_name,
                      p.iso_class ? fmt::format("{} (seed {})", p.iso_class, p.seed) : "smooth",
                      1e3 * r.ppv, r.governing_vdv());
  }
  md << "\n";
}

// The share of passages above each PPV, per receiver, from gnuplot (a temporary, renamed).
void plot(const std::vector<Passage>& passages, const Gathered& g, const fs::path& out) {
  std::string plots;
  std::vector<fs::path> data;
  for (std::size_t k = 0; k < g.distances.size(); ++k) {
    std::vector<double> ppv = ppv_at(passages, g, k);
    std::sort(ppv.begin(), ppv.end());
    data.push_back(out / fmt::format(".exceedance{}.dat", k));
    std::ofstream points(data.back());
    for (std::size_t i = 0; i < ppv.size(); ++i)
      points << ppv[i] << " "
             << 100.0 * static_cast<double>(ppv.size() - i) / static_cast<double>(ppv.size())
             << "\n";
    plots += fmt::format("{}'{}' using 1:2 with steps lw 1.5 title '{:g} m'",
                         plots.empty() ? "" : ",", data.back().string(), g.distances[k]);
  }
  plot_png(out / "ppv_exceedance.png",
           fmt::format("set grid; set logscale xy; set key noenhanced\n"
                       "set title 'Passages above a peak particle velocity, by distance from the "
                       "road'\n"
                       "set xlabel 'PPV [mm/s]'; set ylabel 'passages above it [%]'\n"
                       "set yrange [{:g}:100]\nplot {}\n",
                       50.0 / static_cast<double>(passages.size()), plots),
           data);
}

}  // namespace

void write_traffic_summary(const std::vector<Passage>& passages, const Population& population,
                           const fs::path& out, long seconds) {
  const Gathered g = gather(passages, out);
  AtomicOutputFile per_passage((out / "passage_ppv.csv").string()),
      percentiles((out / "percentiles.csv").string()), report((out / "report.md").string());
  write_tables(passages, g, per_passage, percentiles);
  std::ostream& md = report.stream();
  md << fmt::format(
      "# Traffic population\n\n{} passages drawn (seed {}), {} distinct vehicle runs (passages of "
      "one vehicle, speed to 1 km/h, bump and road share one), every run's ground response "
      "summed from the ground's transfer functions (transfer.tf); {} s on {} cores.\n\n",
      passages.size(), population.seed, g.runs.size(), seconds, cores());
  write_population(md, passages, population);
  write_percentiles(md, passages, g);
  write_dose(md, passages, g, population);
  write_governing(md, passages, g);
  md << "## Assumptions and limits\n\n"
        "- Each passage is one vehicle alone on the road; passages do not overlap.\n"
        "- The rough stretch starts under a vehicle at rest in static equilibrium (the roughness "
        "faded in over its first metre): the suspension's response to the road before it is not "
        "modelled.\n"
        "- Speeds are rounded to 1 km/h so that passages share vehicle runs (a passage's PPV "
        "within about 3 % of its unrounded speed's on the shipped population).\n"
        "- Each run's ground response is summed from the ground's transfer functions by "
        "reciprocity (within 0.02 % of stepping it on the same mesh, docs/validation.md).\n"
        "- Free field at the ground's surface: a building's foundation and floors change what "
        "its occupants feel.\n\n";
  plot(passages, g, out);
  commit_together({&per_passage, &percentiles, &report});
}

}  // namespace bumpwave::driver
