#include "setup/run_description.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "io/json_object.h"

namespace soil {
namespace {

using nlohmann::json;
using Object = bumpwave::JsonObject;

Material material(const Object& o) {
  Material m{};
  m.shear_wave_speed = o.positive("cs");
  if (o.has("cp") == o.has("nu")) o.fail("", "give either cp or nu");
  if (o.has("nu")) {
    m.pressure_wave_speed = Material::pressure_speed_from(
        m.shear_wave_speed, o.in_range("nu", 0, 0.5, "must be in [0, 0.5)"));
  } else {
    m.pressure_wave_speed = o.positive("cp");
    if (!(m.pressure_wave_speed > m.shear_wave_speed * std::sqrt(2.0)))
      o.fail("cp", "must exceed sqrt(2) cs (Poisson's ratio >= 0)");
  }
  m.density = o.positive("rho");
  m.damping_ratio = o.in_range("damping", 0, 0.5, "must be in [0, 0.5)");
  return m;
}

// [min, max] with min < max (and min >= lo).
std::array<double, 2> range(const Object& o, const std::string& key, double lo = -1e300) {
  const auto& v = o.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    o.fail(key, "must be [min, max]");
  const std::array<double, 2> r{v[0].get<double>(), v[1].get<double>()};
  if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1]))
    o.fail(key, fmt::format("must be [min, max] with min < max (got [{}, {}])", r[0], r[1]));
  if (r[0] < lo) o.fail(key, fmt::format("must start at {} or deeper (got {})", lo, r[0]));
  return r;
}

// site.features: blocks of their own material and open trenches, none overlapping another.
std::vector<SiteFeature> features(const Object& site, const std::string& file) {
  std::vector<SiteFeature> all;
  if (!site.at("features").is_array()) site.fail("features", "must be an array");
  for (std::size_t i = 0; i < site.at("features").size(); ++i) {
    const std::string name = fmt::format("site.features[{}]", i);
    const Object f(site.at("features")[i], name, file,
                   {"kind", "x", "y", "depth", "cs", "cp", "nu", "rho", "damping"});
    SiteFeature feature;
    feature.name = name;
    const std::string kind = f.text("kind");
    if (kind == "trench") {
      feature.kind = SiteFeature::Kind::trench;
      for (const char* key : {"cs", "cp", "nu", "rho", "damping"})
        if (f.has(key)) f.fail(key, "an open trench holds no material (a filled one is a block)");
      feature.depth = {0, f.positive("depth")};
    } else if (kind == "block") {
      feature.material = material(f);
      feature.depth = range(f, "depth", 0);
    } else {
      f.fail("kind", fmt::format("must be \"block\" or \"trench\" (got \"{}\")", kind));
    }
    feature.x = range(f, "x"), feature.y = range(f, "y");
    for (const SiteFeature& other : all)
      if (feature.x[0] < other.x[1] && other.x[0] < feature.x[1] && feature.y[0] < other.y[1] &&
          other.y[0] < feature.y[1] && feature.depth[0] < other.depth[1] &&
          other.depth[0] < feature.depth[1])
        f.fail("", fmt::format("overlaps {} (features may touch, not overlap)", other.name));
    all.push_back(feature);
  }
  return all;
}

// site.pavement: the road's layers from its surface down, {"layers": [...], "width": w}:
// without a width the site's top layers; with one a strip of blocks w wide about the vehicle's
// centre line y = 0, along the whole box.
RunDescription::Pavement add_pavement(const Object& s, const std::string& file,
                                      std::vector<Layer>& layers,
                                      std::vector<SiteFeature>& strips) {
  const Object p = s.object("pavement", {"layers", "width"});
  if (!p.has("layers") || !p.at("layers").is_array() || p.at("layers").empty())
    p.fail("layers", "must be a non-empty array of layers (thickness, cs, cp or nu, rho, damping)");
  std::vector<Layer> road;
  for (std::size_t i = 0; i < p.at("layers").size(); ++i) {
    const Object l(p.at("layers")[i], fmt::format("site.pavement.layers[{}]", i), file,
                   {"thickness", "cs", "cp", "nu", "rho", "damping"});
    road.push_back({l.positive("thickness"), material(l)});
  }
  RunDescription::Pavement given{static_cast<int>(road.size()), {}};
  if (!p.has("width")) {
    layers.insert(layers.begin(), road.begin(), road.end());
    return given;
  }
  const double half = 0.5 * p.positive("width");
  double top = 0;
  for (std::size_t i = 0; i < road.size(); ++i) {
    SiteFeature f;
    f.name = fmt::format("site.pavement.layers[{}]", i);
    f.along_road = true;
    f.x = {-1e300, 1e300}, f.y = {-half, half}, f.depth = {top, top + road[i].thickness};
    f.material = road[i].material;
    top += road[i].thickness;
    strips.push_back(f);
  }
  given.width = 2 * half;
  return given;
}

// A layer's bottom dipping by dip_deg towards dip_direction_deg (0: +x along the road, 90: +y
// across it, the default): d(depth)/dx and d(depth)/dy.
std::array<double, 2> bottom_gradient(const Object& layer) {
  if (!layer.has("dip_deg")) {
    if (layer.has("dip_direction_deg")) layer.fail("dip_direction_deg", "needs dip_deg");
    return {0, 0};
  }
  constexpr double degree = std::numbers::pi / 180;
  const double dip = layer.in_range("dip_deg", 0, 45, "must be in [0, 45) degrees");
  const double towards = layer.has("dip_direction_deg") ? layer.number("dip_direction_deg") : 90;
  const double slope = std::tan(dip * degree);
  const double gx = slope * std::cos(towards * degree), gy = slope * std::sin(towards * degree);
  return {std::abs(gx) < 1e-15 ? 0.0 : gx, std::abs(gy) < 1e-15 ? 0.0 : gy};
}

// site.topography: an embankment carrying the road or a cutting with the road in it, across y.
void add_topography(const Object& site, SoilProfile& profile) {
  const Object t =
      site.object("topography", {"kind", "height", "depth", "crest_width", "bottom_width", "slope",
                                 "centre_y", "cs", "cp", "nu", "rho", "damping"});
  Topography shape;
  const std::string kind = t.text("kind");
  Material fill{};
  if (kind == "embankment") {
    shape.kind = Topography::Kind::embankment;
    for (const char* key : {"depth", "bottom_width"})
      if (t.has(key)) t.fail(key, "is a cutting's (an embankment has a height and crest_width)");
    shape.height = t.positive("height");
    shape.top_width = t.positive("crest_width");
    fill = material(t);
  } else if (kind == "cutting") {
    shape.kind = Topography::Kind::cutting;
    for (const char* key : {"height", "crest_width", "cs", "cp", "nu", "rho", "damping"})
      if (t.has(key))
        t.fail(key, "is an embankment's (a cutting has a depth and bottom_width, no material)");
    shape.height = t.positive("depth");
    shape.top_width = t.positive("bottom_width");
  } else {
    t.fail("kind", fmt::format("must be \"embankment\" or \"cutting\" (got \"{}\")", kind));
  }
  shape.slope = t.in_range("slope", 0, 100, "must be in [0, 100] (horizontal per vertical)");
  shape.centre_y = t.has("centre_y") ? t.number("centre_y") : 0.0;
  profile.set_topography(shape, fill);
}

}  // namespace

namespace {

// resolution.coarsening_depth: a depth (0: none) or ascending depths, each in (0, R/2).
std::vector<double> coarsening_depths(const Object& res, double radius) {
  const auto& v = res.at("coarsening_depth");
  if (!v.is_array()) {
    const double depth = res.in_range("coarsening_depth", 0, 0.5 * radius,
                                      "must lie in [0, R/2) (0: no coarser cells)");
    return depth > 0 ? std::vector<double>{depth} : std::vector<double>{};
  }
  std::vector<double> depths;
  for (const auto& d : v) {
    if (!d.is_number() || !std::isfinite(d.get<double>()))
      res.fail("coarsening_depth", "must be a finite number or a list of them");
    const double depth = d.get<double>();
    if (!(depth > (depths.empty() ? 0 : depths.back()) && depth < 0.5 * radius))
      res.fail("coarsening_depth",
               fmt::format("the depths must rise from above 0 to below R/2 = {} m (got {})",
                           0.5 * radius, depth));
    depths.push_back(depth);
  }
  return depths;
}

}  // namespace

RunDescription parse_run_description(const std::string& text, const std::string& file) {
  const json j = bumpwave::parse_json_refusing_duplicates(text, file);
  RunDescription r;
  r.file = file;
  const Object root(j, "", file,
                    {"site", "domain", "resolution", "time", "load", "receivers", "outputs"});
  // Site: layers over a half-space.
  const Object s =
      root.object("site", {"layers", "halfspace", "reference_frequency", "damping_model",
                           "damping_band", "features", "pavement", "topography"});
  std::vector<Layer> layers;
  if (s.has("layers")) {
    if (!s.at("layers").is_array()) s.fail("layers", "must be an array");
    for (std::size_t i = 0; i < s.at("layers").size(); ++i) {
      const Object l(
          s.at("layers")[i], fmt::format("site.layers[{}]", i), file,
          {"thickness", "cs", "cp", "nu", "rho", "damping", "dip_deg", "dip_direction_deg"});
      layers.push_back({l.positive("thickness"), material(l)});
      layers.back().bottom_gradient = bottom_gradient(l);
    }
  }
  std::vector<SiteFeature> strips;
  if (s.has("pavement")) r.pavement = add_pavement(s, file, layers, strips);
  r.site = SoilProfile(std::move(layers),
                       material(s.object("halfspace", {"cs", "cp", "nu", "rho", "damping"})));
  std::vector<SiteFeature> all = s.has("features") ? features(s, file) : std::vector<SiteFeature>{};
  for (const SiteFeature& strip : strips)
    for (const SiteFeature& f : all)
      if (strip.y[0] < f.y[1] && f.y[0] < strip.y[1] && strip.depth[0] < f.depth[1] &&
          f.depth[0] < strip.depth[1])
        throw std::invalid_argument(
            fmt::format("{}: {}: overlaps the pavement's {} (features may lie beside or below it)",
                        file, f.name, strip.name));
  all.insert(all.end(), strips.begin(), strips.end());
  if (!all.empty()) r.site.set_features(std::move(all));
  if (s.has("topography")) {
    if (s.has("pavement"))
      s.fail("topography", "an embankment or cutting with site.pavement is not modelled yet");
    add_topography(s, r.site);
  }
  // Domain and resolution.
  const Object d =
      root.object("domain", {"shape", "radius", "half_length", "half_width", "depth", "centre",
                             "symmetry", "core_fraction", "absorbing_layer", "layer_reflection"});
  r.domain_radius = d.positive("radius");
  // By default a layered site gets the box, whose cells no interface cuts (measured on the
  // two-layer site: 1.2-1.6 % RMS at 2-16 m, where the hemisphere's shell misses 3 % at 2 m), and
  // the homogeneous half-space the hemisphere (its shell the cheaper for the same reach).
  const bool shaped = !r.site.features().empty() || !r.site.topography().flat() || r.site.dipping();
  if (!r.site.layers().empty() || shaped) r.domain_shape = DomainShape::box;
  if (d.has("shape")) {
    const std::string shape = d.text("shape");
    if (shape == "box")
      r.domain_shape = DomainShape::box;
    else if (shape == "hemisphere" && shaped)
      d.fail("shape",
             "a hemisphere cannot hold site.features, site.topography or dipping layers: they "
             "need the box (\"box\")");
    else if (shape == "hemisphere")
      r.domain_shape = DomainShape::hemisphere;
    else
      d.fail("shape", fmt::format("must be \"hemisphere\" or \"box\" (got \"{}\")", shape));
  }
  const char* extents[3] = {"half_length", "half_width", "depth"};
  for (int k = 0; k < 3; ++k) {
    r.box_extent[k] = r.domain_radius;
    if (!d.has(extents[k])) continue;
    if (r.domain_shape != DomainShape::box) d.fail(extents[k], "is a box's (domain.shape \"box\")");
    r.box_extent[k] = d.positive(extents[k]);
  }
  if (d.has("absorbing_layer"))
    r.absorbing_layer = d.in_range("absorbing_layer", 0, 0.5 * r.domain_radius,
                                   "must lie in [0, R/2) (0: no layer)");
  if (d.has("layer_reflection"))
    r.layer_reflection = d.in_range("layer_reflection", 1e-6, 0.5, "must lie in [1e-6, 0.5)");
  if (d.has("core_fraction"))
    r.core_fraction = d.in_range("core_fraction", 0.1, 0.55, "must lie in [0.1, 0.55)");
  if (d.has("centre")) {
    const auto& c = d.at("centre");
    if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
      d.fail("centre", "must be [x, y]");
    r.domain_centre = std::array<double, 2>{c[0].get<double>(), c[1].get<double>()};
  }
  if (d.has("symmetry")) {
    if (!d.at("symmetry").is_boolean()) d.fail("symmetry", "must be true or false");
    r.use_symmetry = d.at("symmetry").get<bool>();
  }
  const Object res =
      root.object("resolution", {"fmax", "order", "points_per_wavelength",
                                 "elements_per_wavelength", "element_size", "path_split",
                                 "path_depth", "coarsening_depth", "near_load_refinement"});
  r.max_frequency = res.positive("fmax");
  // Within the band the damping is fitted over, where the model is constant-Q.
  if (s.has("reference_frequency") && s.at("reference_frequency") == "loads")
    r.reference_frequency_from_loads = true;
  else if (s.has("reference_frequency"))
    r.site.set_reference_frequency(
        s.in_range("reference_frequency", 1.0, std::max(r.max_frequency, 2.0) * (1 + 1e-12),
                   fmt::format("must lie in the damping's band [1, {:g}] Hz (resolution.fmax)",
                               std::max(r.max_frequency, 2.0))
                       .c_str()));
  if (s.has("damping_model")) {
    const std::string model = s.text("damping_model");
    if (model == "hysteretic")
      r.site.set_damping_model(DampingModel::hysteretic);
    else if (model != "constant_q")
      s.fail("damping_model",
             fmt::format("must be \"constant_q\" or \"hysteretic\" (got \"{}\")", model));
  }
  const bool hysteretic = r.site.damping_model() == DampingModel::hysteretic;
  // The hysteretic fit holds the given speeds over its whole band: no reference frequency.
  if (hysteretic && s.has("reference_frequency"))
    s.fail("reference_frequency",
           "is the constant-Q model's (site.damping_model \"constant_q\"): the hysteretic fit "
           "holds the given speeds over its band");
  if (s.has("damping_band")) {
    if (!hysteretic)
      s.fail("damping_band", "is the hysteretic model's (site.damping_model \"hysteretic\")");
    const auto& b = s.at("damping_band");
    const double top = std::max(r.max_frequency, 2.0);
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number())
      s.fail("damping_band", "must be [f1, f2] in Hz");
    const double f1 = b[0].get<double>(), f2 = b[1].get<double>();
    if (!(f1 >= 0.1 && f2 <= top * (1 + 1e-12) && f2 >= 1.5 * f1))
      s.fail("damping_band",
             fmt::format("must be [f1, f2] with 0.1 Hz <= f1, f2 >= 1.5 f1 and f2 <= {:g} Hz "
                         "(resolution.fmax) (got [{:g}, {:g}])",
                         top, f1, f2));
    r.damping_band = std::array<double, 2>{f1, f2};
  }
  if (res.has("order")) {
    const double order = res.number("order");
    if (order == 1)
      res.fail("order",
               "1, the trilinear hexahedra, was removed in version 0.7: every validation "
               "test passes on the spectral elements (orders 2 to 8, default 4)");
    if (!(order >= 2 && order <= 8 && order == std::floor(order)))
      res.fail("order", fmt::format("must be a whole number from 2 to 8 (got {})", order));
    r.order = static_cast<int>(order);
  }
  if (res.has("points_per_wavelength")) {
    r.points_per_wavelength = res.positive("points_per_wavelength");
  }
  if (res.has("elements_per_wavelength")) {
    r.elements_per_wavelength = res.positive("elements_per_wavelength");
    r.elements_per_wavelength_given = true;
  }
  if (res.has("element_size")) r.element_size = res.positive("element_size");
  if (res.has("path_split")) {
    const double split = res.number("path_split");
    if (!(split >= 1 && split <= 4 && split == std::floor(split)))
      res.fail("path_split", fmt::format("must be a whole number from 1 to 4 (got {})", split));
    r.path_split = static_cast<int>(split);
  }
  if (res.has("near_load_refinement")) {
    if (r.domain_shape != DomainShape::box)
      res.fail("near_load_refinement", "is a box's (domain.shape \"box\")");
    r.near_load_refinement = res.in_range("near_load_refinement", 0, r.domain_radius,
                                          "must lie in [0, domain.radius) (0: none)");
  }
  if (res.has("coarsening_depth")) r.coarsening_depths = coarsening_depths(res, r.domain_radius);
  // Time.
  const Object t = root.object("time", {"duration", "step", "scheme", "hht_alpha", "local_steps",
                                        "stiff_elements", "implicit_solve"});
  r.duration = t.positive("duration");
  if (t.has("step")) r.time_step = t.positive("step");
  using Stiff = RunDescription::StiffElements;
  if (t.has("local_steps")) {
    if (!t.at("local_steps").is_boolean()) t.fail("local_steps", "must be true or false");
    if (t.has("stiff_elements"))
      t.fail("local_steps", "is the older form of time.stiff_elements: give one of them");
    r.stiff_elements = t.at("local_steps").get<bool>() ? Stiff::substeps : Stiff::explicit_step;
  }
  if (t.has("stiff_elements")) {
    const std::string how = t.text("stiff_elements");
    if (how == "implicit")
      r.stiff_elements = Stiff::implicit;
    else if (how == "substeps")
      r.stiff_elements = Stiff::substeps;
    else if (how == "explicit")
      r.stiff_elements = Stiff::explicit_step;
    else
      t.fail("stiff_elements", "must be \"implicit\", \"substeps\" or \"explicit\"");
  }
  if (t.has("implicit_solve")) {
    const std::string how = t.text("implicit_solve");
    using Solve = RunDescription::ImplicitSolve;
    if (how == "one_process")
      r.implicit_solve = Solve::one_process;
    else if (how == "every_process")
      r.implicit_solve = Solve::every_process;
    else if (how != "auto")
      t.fail("implicit_solve", "must be \"auto\", \"one_process\" or \"every_process\"");
  }
  // Earlier run files name the scheme; explicit is the only one (Newmark went with the
  // trilinear hexahedra in 0.7).
  if (t.has("scheme") && t.text("scheme") != "explicit")
    t.fail("scheme", "must be explicit (newmark was the trilinear hexahedra's, removed in 0.7)");
  if (t.has("hht_alpha")) t.fail("hht_alpha", "applied to the newmark scheme, removed in 0.7");
  // Load: a vehicle's load file or a test pulse.
  const Object l = root.object("load", {"file", "cases", "pulse"});
  if (l.has("file") + l.has("cases") + l.has("pulse") != 1)
    l.fail("", "give one of file, cases or pulse");
  auto resolved = [&](const std::string& name) {
    return (std::filesystem::path(file).parent_path() / name).lexically_normal().string();
  };
  if (l.has("file")) {
    r.load_cases.push_back({"", resolved(l.text("file")), std::nullopt});
  } else if (l.has("cases")) {
    if (!l.at("cases").is_array() || l.at("cases").empty())
      l.fail("cases", "must be a non-empty array of {\"name\", \"file\"}");
    for (std::size_t i = 0; i < l.at("cases").size(); ++i) {
      const Object c(l.at("cases")[i], fmt::format("load.cases[{}]", i), file,
                     {"name", "file", "duration"});
      const std::string name = c.text("name");
      if (name.empty() || name.find('/') != std::string::npos || name.starts_with("."))
        c.fail("name", "must be a plain directory name");
      for (const LoadCase& other : r.load_cases)
        if (other.name == name) c.fail("name", "appears twice");
      std::optional<double> own;
      if (c.has("duration")) {
        own = c.positive("duration");
        if (*own > r.duration) c.fail("duration", "must not exceed time.duration");
      }
      r.load_cases.push_back({name, resolved(c.text("file")), own});
    }
  } else {
    const Object p =
        l.object("pulse", {"kind", "amplitude", "duration", "frequency", "x", "y", "half_size"});
    TestPulse pulse;
    const std::string kind = p.text("kind");
    if (kind == "hann")
      pulse.kind = PulseKind::hann, pulse.duration = p.positive("duration");
    else if (kind == "ricker")
      pulse.kind = PulseKind::ricker, pulse.frequency = p.positive("frequency");
    else if (kind == "step")
      pulse.kind = PulseKind::smoothed_step, pulse.duration = p.positive("duration");
    else
      p.fail("kind", "must be hann, ricker or step");
    pulse.amplitude = p.number("amplitude");
    if (p.has("x")) pulse.x = p.number("x");
    if (p.has("y")) pulse.y = p.number("y");
    if (p.has("half_size")) pulse.half_size = p.positive("half_size");
    r.pulse = pulse;
  }
  // Receivers: points, or a line across the road at given distances.
  const Object rc = root.object("receivers", {"points", "line"});
  if (rc.has("points")) {
    if (!rc.at("points").is_array()) rc.fail("points", "must be a list of [x, y]");
    for (const auto& point : rc.at("points")) {
      if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number())
        rc.fail("points", "each point must be [x, y]");
      r.receivers.push_back({point[0].get<double>(), point[1].get<double>()});
    }
  }
  if (rc.has("line")) {
    const Object line = rc.object("line", {"x", "distances"});
    const double x = line.has("x") ? line.number("x") : 0.0;
    if (!line.at("distances").is_array()) line.fail("distances", "must be a list of numbers");
    for (const auto& distance : line.at("distances")) {
      if (!distance.is_number() || !(distance.get<double>() >= 0))
        line.fail("distances", "must be non-negative numbers");
      r.receivers.push_back({x, distance.get<double>()});
    }
  }
  if (r.receivers.empty()) rc.fail("", "give points or a line");
  if (root.has("outputs")) {
    const Object o = root.object("outputs", {"snapshots"});
    if (o.has("snapshots")) r.snapshot_interval = o.positive("snapshots");
  }
  return r;
}

RunDescription read_run_description(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open run file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_run_description(text.str(), path);
}

}  // namespace soil
