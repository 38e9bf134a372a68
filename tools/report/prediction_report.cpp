// Writes the prediction's report (Markdown): what was run (from the load file's header, the
// version and date), the axle loads (lift-off flagged), the soil model in a table, per
// receiver the PPV in each standard's definition with its dominant frequency and distances
// from the centre line and the nearest wheel track, the assessment against DIN 4150-3,
// BS 7385-2 and BS 5228-2 (vibration_criteria.h), a conclusion, assumptions and limits.
// Usage: prediction_report --loads LOADS.csv --axles AXLE_LOADS.csv --soil SOIL_DIR
//        --site TEXT --out REPORT.md
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "html_page.h"
#include "insertion_loss.h"
#include "io/atomic_output_file.h"
#include "io/csv_file.h"
#include "io/file_checksum.h"
#include "soil_record.h"
#include "vibration_criteria.h"
#include "vibration_dose.h"

namespace {

using Row = std::vector<double>;

// A CSV file's rows as numbers (a name column NaN), its columns found by name (the one CSV
// reader, runtime/csv_file.h), so that a reordered or missing column is an error naming it
// instead of a silently wrong number.
class Table {
 public:
  explicit Table(const std::string& path) : csv_(bumpwave::read_csv_table(path)) {
    for (const auto& fields : csv_.rows) {
      Row row;
      for (const std::string& field : fields) {
        double value = std::nan("");
        bumpwave::parse_finite(field, value);
        row.push_back(value);
      }
      rows.push_back(std::move(row));
    }
  }
  int column(const std::string& name) const { return static_cast<int>(csv_.column(name)); }
  const std::vector<std::string>& names() const { return csv_.names; }
  std::vector<Row> rows;

 private:
  bumpwave::CsvTable csv_;
};

// The frequency (>= 1 Hz) of the largest amplitude in the receiver's spectrum of the velocity
// component named (vx, vy, vz).
double dominant_frequency(const Table& spectra, int receiver, const std::string& component) {
  const int id = spectra.column("receiver"), f = spectra.column("f_Hz"),
            v = spectra.column(component + "_m_s_per_Hz");
  double best = -1, frequency = 0;
  for (const Row& r : spectra.rows)
    if (static_cast<int>(r[id]) == receiver && r[f] >= 1 && r[v] > best)
      best = r[v], frequency = r[f];
  return frequency;
}

void write_axles(std::ostream& out, const std::string& path) {
  const Table table(path);
  const std::vector<Row>& rows = table.rows;
  const std::vector<std::string>& names = table.names();
  out << "## Axle loads\n\n| axle | static [kN] | peak [kN] | minimum [kN] | peak / static |\n"
         "|---|---|---|---|---|\n";
  std::vector<std::string> lifted;
  for (std::size_t c = 1; c < names.size(); ++c) {
    double peak = rows[0][c], low = rows[0][c];
    for (const Row& r : rows) peak = std::max(peak, r[c]), low = std::min(low, r[c]);
    const std::string axle = names[c].substr(0, names[c].find("_kN"));
    out << fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} |\n", axle, rows[0][c], peak, low,
                       peak / rows[0][c]);
    if (low < 0.01 * rows[0][c]) lifted.push_back(axle);
  }
  for (const std::string& axle : lifted)
    out << fmt::format(
        "\n**The {} axle leaves the road** (its load falls to zero): its tyres lose contact "
        "over the bump and land again; the landing's impact is in the loads, but the tyre model's "
        "behaviour there (no rebound of the tread) is the least certain part of them.\n",
        axle);
  out << "\n![axle loads](axle_loads.png)\n![axle load spectra](axle_spectra.png)\n\n";
}

// The wheel tracks' lateral positions (y of each tyre at the first sample).
std::vector<double> wheel_tracks(const std::string& loads) {
  const Table table(loads);
  const int t = table.column("t"), y = table.column("y");
  std::vector<double> ys;
  const double t0 = table.rows.front()[t];
  for (const Row& r : table.rows) {
    if (r[t] != t0) break;
    if (std::find(ys.begin(), ys.end(), r[y]) == ys.end()) ys.push_back(r[y]);
  }
  return ys;
}

// Per receiver: the PPV each standard uses, with its dominant frequency. DIN 4150-3 and
// BS 7385-2 take the largest of the three components' peaks (at the foundation), BS 5228-2
// the peak particle velocity (here also the largest component), the reference study |v_z|
// (its Eq. 5); the vector sum is the largest of all.
struct Assessed {
  double distance, track, vector, component, vertical, frequency;
  std::string foundation;  // the surface block the receiver stands on (none: free field)
};

std::vector<Assessed> write_ppv(std::ostream& out, const std::string& soil,
                                const std::vector<double>& tracks, const nlohmann::json& record) {
  const Table ppv(soil + "/ppv.csv"), spectra(soil + "/spectra.csv");
  const int id = ppv.column("receiver"), x = ppv.column("x_m"), y = ppv.column("y_m"),
            d = ppv.column("distance_m"), px = ppv.column("ppv_x_m_s"),
            py = ppv.column("ppv_y_m_s"), pz = ppv.column("ppv_z_m_s"),
            vector = ppv.column("ppv_m_s");
  out << "## Peak particle velocity\n\nDistances from the vehicle's centre line, and from the "
         "nearest wheel track.\n\n"
         "| from the centre line [m] | from the nearest track [m] | PPV x [mm/s] | PPV y [mm/s] | "
         "PPV z [mm/s] | largest component [mm/s] | vector sum [mm/s] | dominant f [Hz] |\n"
         "|---|---|---|---|---|---|---|---|\n";
  std::vector<Assessed> assessed;
  for (const Row& r : ppv.rows) {
    // The dominant frequency of the component with the largest peak.
    const double largest = 1e3 * std::max({r[px], r[py], r[pz]});
    const std::string component = r[pz] >= std::max(r[px], r[py]) ? "vz"
                                  : r[py] >= r[px]                ? "vy"
                                                                  : "vx";
    const double f = dominant_frequency(spectra, static_cast<int>(r[id]), component);
    double track = 1e300;
    for (double at : tracks) track = std::min(track, std::abs(r[y] - at));
    out << fmt::format(
        "| {:.1f} | {:.1f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.1f} |\n", r[d], track,
        1e3 * r[px], 1e3 * r[py], 1e3 * r[pz], largest, 1e3 * r[vector], f);
    assessed.push_back({r[d], track, 1e3 * r[vector], largest, 1e3 * r[pz], f,
                        report::foundation_under(record, r[x], r[y])});
  }
  out << "\n![PPV against distance](soil/ppv_distance.png)\n"
         "![velocity history](soil/velocity_history.png)\n"
         "![velocity spectrum](soil/velocity_spectrum.png)\n"
         "![one-third octave bands](soil/third_octaves.png)\n"
         "![the site across the road](soil/site_section.png)\n\n";
  return assessed;
}

void write_assessment(std::ostream& out, const std::vector<Assessed>& assessed) {
  out << "## Assessment\n\nEach standard with the PPV it defines: DIN 4150-3 and BS 7385-2 the "
         "largest component, BS 5228-2 the peak particle velocity (largest component); guide "
         "values at each receiver's dominant frequency, and the share of each that the PPV "
         "uses.\n\n"
         "| from the centre line [m] | largest component [mm/s] | f [Hz] | DIN 4150-3 line 1 | "
         "line "
         "2 (dwellings) | line 3 (sensitive) | BS 7385-2 line 2 | BS 5228-2 (people) |\n"
         "|---|---|---|---|---|---|---|---|\n";
  auto share = [](double ppv, double limit) {
    return fmt::format("{:.1f} mm/s ({:.0f} %)", limit, 100 * ppv / limit);
  };
  double worst_share = 0, worst_distance = 0;
  bool on_foundation = false;
  for (const Assessed& a : assessed) {
    on_foundation = on_foundation || !a.foundation.empty();
    const double line3 = report::din4150_guide_value(3, a.frequency);
    if (a.component / line3 > worst_share)
      worst_share = a.component / line3, worst_distance = a.distance;
    out << fmt::format(
        "| {:.1f}{} | {:.3f} | {:.1f} | {} | {} | {} | {}{} | {} |\n", a.distance,
        a.foundation.empty() ? "" : fmt::format(" (on the foundation {})", a.foundation),
        a.component, a.frequency, share(a.component, report::din4150_guide_value(1, a.frequency)),
        share(a.component, report::din4150_guide_value(2, a.frequency)), share(a.component, line3),
        share(a.component, report::bs7385_guide_value(2, a.frequency)),
        a.frequency < 4 ? " (below 4 Hz: 4 Hz value)" : "", report::bs5228_perception(a.component));
  }
  out << "\nThe reference study assesses |v_z| (its Eq. 5): ";
  for (std::size_t i = 0; i < assessed.size(); ++i)
    out << fmt::format("{}{:.3f} mm/s at {:.0f} m", i ? ", " : "", assessed[i].vertical,
                       assessed[i].distance);
  if (on_foundation)
    out << ".\n\nDIN 4150-3 and BS 7385-2 values apply to the foundation of a building: at the "
           "receivers on a foundation they are assessed as written (the slab's own motion on "
           "the ground, the building above it not modelled); the others are free-field "
           "predictions, beside them.\n\n";
  else
    out << ".\n\nDIN 4150-3 and BS 7385-2 values apply to the foundation of a building; these "
           "are free-field predictions, without the building's own response.\n\n";
  const Assessed& nearest = assessed.front();
  out << fmt::format(
      "**Conclusion.** The largest component of the ground's velocity is {:.2f} mm/s at {:.0f} m "
      "from the centre line ({:.1f} m from the nearest wheel track), {:.0f} % of DIN 4150-3's "
      "guide value for sensitive buildings at its {:.1f} Hz (the largest share, at {:.0f} m: "
      "{:.0f} %): {}.\n\n",
      nearest.component, nearest.distance, nearest.track,
      100 * nearest.component / report::din4150_guide_value(3, nearest.frequency),
      nearest.frequency, worst_distance, 100 * worst_share,
      worst_share < 1 ? "below the guide values for building damage at every receiver"
                      : "ABOVE the guide value for sensitive buildings at some receivers");
}

// BS 6472-1: the vibration dose of one passage per receiver, the governing axis (W_b vertical,
// W_d horizontal), and how many passages a day or night reach the lower bound of "low
// probability of adverse comment" in residential buildings.
void write_human_response(std::ostream& out, const std::string& soil) {
  const Table receivers(soil + "/receivers.csv");
  const int t = receivers.column("t_s"), id = receivers.column("receiver"),
            y = receivers.column("y_m");
  const int v[3] = {receivers.column("vx_m_s"), receivers.column("vy_m_s"),
                    receivers.column("vz_m_s")};
  std::map<int, std::array<std::vector<double>, 3>> histories;
  std::map<int, double> distance;
  std::vector<double> times;
  for (const Row& r : receivers.rows) {
    const int k = static_cast<int>(r[id]);
    for (int c = 0; c < 3; ++c) histories[k][c].push_back(r[v[c]]);
    distance[k] = std::abs(r[y]);
    if (k == 0) times.push_back(r[t]);
  }
  const double dt = times.size() > 1 ? times[1] - times[0] : 1e-3;
  out << "## Human response (BS 6472-1)\n\nVibration dose value of one passage, from the "
         "frequency-weighted acceleration (W_d across and along the road, W_b vertical), and the "
         "passages that would bring a residential building's day (16 h) to 0.2 m/s^1.75 and its "
         "night (8 h) to 0.1 m/s^1.75, the lower bounds of \"low probability of adverse "
         "comment\" (Table 1). Free field: the building's floors may amplify it.\n\n"
         "| from the centre line [m] | VDV x [m/s^1.75] | VDV y | VDV z | governing | passages "
         "per day | per night |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [k, h] : histories) {
    double vdv[3];
    for (int c = 0; c < 3; ++c)
      vdv[c] = report::vibration_dose(
          h[c], dt, c == 2 ? report::Weighting::wb_vertical : report::Weighting::wd_horizontal);
    const double worst = std::max({vdv[0], vdv[1], vdv[2]});
    auto passages = [&](double limit) { return std::pow(limit / worst, 4); };
    out << fmt::format("| {:.1f} | {:.2e} | {:.2e} | {:.2e} | {} | {:.3g} | {:.3g} |\n",
                       distance[k], vdv[0], vdv[1], vdv[2],
                       worst == vdv[2]   ? "z"
                       : worst == vdv[1] ? "y"
                                         : "x",
                       passages(report::vdv_day_low), passages(report::vdv_night_low));
  }
  out << "\n";
}

void write_assumptions(std::ostream& out, const std::string& loads, const nlohmann::json& record) {
  std::string changed = "-", model = "fl6_planar", description;
  for (const std::string& line : bumpwave::read_csv_comments(loads)) {
    if (line.starts_with("parameters changed from defaults: "))
      changed = line.substr(std::string("parameters changed from defaults: ").size());
    if (line.starts_with("model: ")) {
      const std::string rest = line.substr(7);
      model = rest.substr(0, rest.find(' '));
      const auto open = rest.find('(');
      if (open != std::string::npos) description = rest.substr(open + 1, rest.size() - open - 2);
    }
  }
  const bool planar = model == "fl6_planar" || description.find("planar") != std::string::npos;
  const std::string data =
      model == "fl6_planar"
          ? "a representative FL6-class truck (`models/fl6_planar.mbs`, docs/vehicles.md)"
          : fmt::format("a representative vehicle, {} (`models/{}.mbs`, docs/vehicles.md)",
                        description.empty() ? model : description, model);
  out << "## Assumptions and limits\n\n"
      << "- **Vehicle data**: " << data
      << ", not a measured vehicle; parameters changed from those: " << changed << ".\n"
      << (planar ? "- **Vehicle model**: planar (bounce and pitch of the bodies, axle bounce), "
                   "the same profile under both tracks; no roll.\n"
                 : "- **Vehicle model**: spatial (bounce, pitch and roll), each tyre on the "
                   "road under its own track and lateral position.\n")
      << report::pavement_assumption(record.at("site"))
      << report::damping_assumption(record.at("damping")) << report::buildings_assumption(record)
      << "- **The window**: the soil model steps the time span of its run file (by default until "
         "every tyre's load has settled after the road, at least 1.5 s); motion after it is "
         "not in the PPV.\n"
      << report::border_assumption(record.at("border")) << report::resolution_assumption(record);
}

}  // namespace

int main(int argc, char** argv) {
  std::string loads, axles, soil, site, out_path;
  CLI::App app{"prediction_report: the prediction's Markdown report with its assessment"};
  app.set_version_flag("--version", "prediction_report (Bumpwave " BUMPWAVE_VERSION ")");
  app.add_option("--loads", loads, "the vehicle's load file")->required();
  app.add_option("--axles", axles, "axle loads (tools/plots/axle-loads' axle_loads.csv)")
      ->required();
  app.add_option("--soil", soil, "soilfe's output directory")->required();
  app.add_option("--site", site, "a line describing the site")->required();
  std::string without;
  app.add_option("--without", without,
                 "soilfe's output directory for the same loads without the site's features (the "
                 "insertion loss, side by side)");
  app.add_option("--out", out_path,
                 "report file (Markdown); a self-contained HTML page is written beside it")
      ->required();
  CLI11_PARSE(app, argc, argv);
  try {
    const nlohmann::json record = report::read_soil_record(soil);
    report::check_same_run(loads, soil, record);
    std::ostringstream out;
    out << "# Bumpwave prediction\n\n## Run\n\n";
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    out << "- report: Bumpwave " BUMPWAVE_VERSION ", " << date << "\n";
    for (const std::string& line : bumpwave::read_csv_comments(loads))
      if (!line.starts_with("units") && !line.starts_with("bumpwave") &&
          !line.starts_with("written by"))
        out << "- " << line << "\n";
    out << "- site: " << site << "\n\n";
    write_axles(out, axles);
    report::write_soil_model(out, record, site);
    const auto assessed = write_ppv(out, soil, wheel_tracks(loads), record);
    write_assessment(out, assessed);
    if (!without.empty()) report::write_insertion_loss(out, soil, without);
    write_human_response(out, soil);
    write_assumptions(out, loads, record);
    const std::filesystem::path html_path =
        std::filesystem::path(out_path).replace_extension(".html");
    bumpwave::AtomicOutputFile markdown(out_path), html(html_path.string());
    markdown.stream() << out.str();
    html.stream() << report::html_page(out.str(), std::filesystem::path(out_path).parent_path(),
                                       "Bumpwave prediction");
    markdown.commit();
    html.commit();
    std::cout << "prediction_report: wrote " << out_path << " and " << html_path.string() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "prediction_report: error: " << e.what() << "\n";
    return 1;
  }
}
