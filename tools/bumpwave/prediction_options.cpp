#include "prediction_options.h"

#include <functional>
#include <map>

namespace bumpwave::driver {

const OptionHelp predict_option_help[19] = {
    {"out", "DIR", "output folder (default results); written whole or not at all"},
    {"vehicle", "NAME", "any vehicle models/CMakeLists.txt builds (default fl6)"},
    {"speed", "KMH", "forward speed in (0, 250] km/h (default 30)"},
    {"shape", "SHAPE", "trapezoid|halfsine|arc|cleat, 1.7 m long from x = 3 m (default trapezoid)"},
    {"height", "M", "the bump's height in (0, 0.5] m (default 0.054)"},
    {"bump", "SPEC", "any road of the vehicle solvers' --bump, in place of --shape and --height"},
    {"receivers-x", "X",
     "where the receivers' line crosses the road (default: the middle of the road as the "
     "vehicle solver placed it)"},
    {"site", "NAME",
     "reference (tools/scenarios/reference.json's site) or layered (default reference, or the "
     "scenario file's own)"},
    {"fmax", "HZ", "highest frequency resolved, in (0, 200] Hz (default 50)"},
    {"radius", "M",
     "the soil domain's radius in (0, 500] m: a hemisphere's, or a box's half-length, "
     "half-width and depth (default 32)"},
    {"domain", "SHAPE",
     "box or hemisphere (default: a box on a layered site, whose cells no interface cuts; a "
     "hemisphere on a homogeneous one)"},
    {"duration", "S",
     "soil time stepped in (0, 60] s (default: until every tyre's load has settled after the "
     "road, within 5 % of its start, plus 0.5 s, at least 1.5 s)"},
    {"coarsening-depth", "M", "cells twice as large below this depth, [0, R/2) m (0: none)"},
    {"distances", "LIST",
     "receivers' distances from the road, in (0, R] m (default \"2, 4, 8, 16\")"},
    {"centre", "X", "the soil domain's centre along the road (default: the load path's middle)"},
    {"transfer", "FILE",
     "the soil by reciprocity from the ground's transfer functions in FILE: reused when they "
     "are of this site, mesh and receivers, else computed (about 5 direct runs) and kept there "
     "for the next prediction (give --centre so that the meshes agree)"},
    {"build-dir", "DIR", "the build tree whose programs run (default: this program's)"},
    {"stage", "STAGE",
     "all|vehicle|soil|report|check|soil-run: one stage on OUT as it is, or (soil-run) print "
     "the soil run file for --load-json (default all)"},
    {"load-json", "JSON", "the soil run file's \"load\" entry, for --stage soil-run"},
};

bool set_option(PredictOptions& o, const std::string& name, const std::string& value) {
  using Setter = std::function<void(PredictOptions&, const std::string&)>;
  static const std::map<std::string, Setter> setters = {
      {"out", [](auto& o, auto& v) { o.out = v; }},
      {"vehicle", [](auto& o, auto& v) { o.vehicle = v; }},
      {"speed", [](auto& o, auto& v) { o.speed = v; }},
      {"shape", [](auto& o, auto& v) { o.shape = v, o.bump.clear(); }},
      {"height", [](auto& o, auto& v) { o.height = v, o.bump.clear(); }},
      {"bump", [](auto& o, auto& v) { o.bump = v; }},
      {"receivers-x", [](auto& o, auto& v) { o.receivers_x = v; }},
      {"site", [](auto& o, auto& v) { o.site = v; }},
      {"fmax", [](auto& o, auto& v) { o.fmax = v; }},
      {"radius", [](auto& o, auto& v) { o.radius = v; }},
      {"domain", [](auto& o, auto& v) { o.domain = v; }},
      {"duration", [](auto& o, auto& v) { o.duration = v; }},
      {"coarsening-depth", [](auto& o, auto& v) { o.coarsening = v; }},
      {"distances", [](auto& o, auto& v) { o.distances = v, o.receivers_json = nullptr; }},
      {"centre", [](auto& o, auto& v) { o.centre = v; }},
      {"transfer", [](auto& o, auto& v) { o.transfer = v; }},
      {"build-dir", [](auto& o, auto& v) { o.build_dir = v; }},
      {"stage", [](auto& o, auto& v) { o.stage = v; }},
      {"load-json", [](auto& o, auto& v) { o.load_json = v; }},
  };
  const auto setter = setters.find(name);
  if (setter == setters.end()) return false;
  setter->second(o, value);
  return true;
}

}  // namespace bumpwave::driver
