// The report's statements of the soil run follow the run's record: its border, damping, site
// and mesh, never a fixed sentence (issue 26: the report had said "dashpots and springs" and
// "7 % echo" of runs that stepped with the perfectly matched layer).
#include "soil_record.h"

#include <catch2/catch.hpp>
#include <sstream>

#include "insertion_loss.h"

namespace {

using nlohmann::json;

// A record as soilfe writes it (docs/soil-run-format.md), with the parts the report reads.
json record(bool layer, bool damped, bool layered) {
  json site = {{"layers", json::array()}, {"halfspace", {{"cs_m_s", 200.0}}}};
  if (layered) site["layers"].push_back({{"thickness_m", 3.0}, {"cs_m_s", 150.0}});
  json border = {{"static", "infinite elements (1/r decay)"}, {"faces", 100}};
  if (layer)
    border["stepping"] = "perfectly matched layer ending on dashpots",
    border["absorbing_layer_m"] = 6.4;
  else
    border["stepping"] = "dashpots and springs, the infinite elements' reaction held";
  json damping = {{"model", "none"}};
  if (damped)
    damping = {{"model", "constant Q"},        {"mechanisms", 3},
               {"band_hz", {1.0, 50.0}},       {"reference_frequency_hz", 7.07},
               {"each_layer_scaled", layered}, {"fitted_xi", 0.02}};
  return {{"site", site},
          {"border", border},
          {"damping", damping},
          {"load_cases", {{{"checksum", "0123456789abcdef"}}}},
          {"resolution", {{"fmax_hz", 50.0}, {"order", 4}, {"element_size_m", 3.2}}},
          {"mesh",
           {{"kind", "half hemisphere"},
            {"radius_m", 32.0},
            {"core_half_width_m", 12.8},
            {"gll_nodes", 56445}}},
          {"time", {{"steps", 8284}, {"time_step_s", 3.38e-4}}},
          {"timings", {{"setup_s", 1.7}, {"stepping_s", 26.0}, {"peak_memory_mb", 101.0}}}};
}

std::string soil_model(const json& r) {
  std::ostringstream out;
  report::write_soil_model(out, r, "a site");
  return out.str();
}

}  // namespace

TEST_CASE("report: the border named and its echo as measured for the border the run used") {
  const json pml = record(true, true, false), dashpots = record(false, true, false);
  CHECK_THAT(soil_model(pml), Catch::Contains("perfectly matched layer of 6.40 m"));
  CHECK_THAT(soil_model(pml), !Catch::Contains("dashpots and springs"));
  CHECK_THAT(report::border_assumption(pml.at("border")), Catch::Contains("0.3 %"));
  CHECK_THAT(report::border_assumption(pml.at("border")), !Catch::Contains("6 %"));
  CHECK_THAT(soil_model(dashpots), Catch::Contains("dashpots and springs"));
  CHECK_THAT(report::border_assumption(dashpots.at("border")), Catch::Contains("6 %"));
}

TEST_CASE("report: the damping as the run had it, none for an undamped ground") {
  CHECK_THAT(soil_model(record(true, false, false)), Catch::Contains("none (an undamped ground)"));
  CHECK_THAT(soil_model(record(true, false, false)), !Catch::Contains("constant Q"));
  CHECK_THAT(report::damping_assumption(record(true, false, false).at("damping")),
             Catch::Contains("undamped"));
  CHECK_THAT(soil_model(record(true, true, false)),
             Catch::Contains("constant Q over 1-50 Hz (3 viscoelastic mechanisms), the speeds as "
                             "given at 7.07 Hz"));
}

TEST_CASE("report: the convergence claim only for the kind of site it was shown on") {
  CHECK_THAT(report::resolution_assumption(record(true, true, false)),
             Catch::Contains("within 2 % of one order higher"));
  CHECK_THAT(report::resolution_assumption(record(true, true, true)),
             Catch::Contains("has not been shown"));
  // A homogeneous ground with a feature or a shaped surface is not the reference site.
  json with_block = record(true, true, false);
  with_block["mesh"]["features"] = json::array({{{"kind", "block"}}});
  CHECK_THAT(report::resolution_assumption(with_block), Catch::Contains("has not been shown"));
  json embankment = record(true, true, false);
  embankment["mesh"]["topography"] = {{"kind", "embankment"}};
  CHECK_THAT(report::resolution_assumption(embankment), Catch::Contains("has not been shown"));
}

TEST_CASE("report: soil results of other loads refused by the record's checksums") {
  CHECK_THROWS_WITH(report::check_same_run("/dev/null", "soil", record(true, true, false)),
                    Catch::Contains("computed from another load file (checksum 0123456789abcdef"));
}

TEST_CASE("report: the pavement and the foundations as the run had them, none otherwise") {
  json r = record(true, true, false);
  r["mesh"]["features"] = json::array();
  CHECK_THAT(report::pavement_assumption(r.at("site")),
             Catch::Contains("Loads straight on the soil"));
  CHECK_THAT(report::buildings_assumption(r), Catch::Contains("free field, no buildings"));
  CHECK(report::foundation_under(r, 3, 12).empty());
  r["site"]["pavement"] = {{"layers", 2}, {"width_m", nullptr}};
  CHECK_THAT(report::pavement_assumption(r.at("site")),
             Catch::Contains("its 2 layers modelled") && Catch::Contains("whole width"));
  r["site"]["pavement"]["width_m"] = 7.0;
  CHECK_THAT(report::pavement_assumption(r.at("site")), Catch::Contains("a strip 7.0 m wide"));
  // A slab at the surface and a buried block: only the slab is a foundation.
  r["mesh"]["features"].push_back({{"name", "site.features[0]"},
                                   {"kind", "block"},
                                   {"x_m", {-2.0, 8.0}},
                                   {"y_m", {8.0, 16.0}},
                                   {"depth_m", {0.0, 0.4}}});
  r["mesh"]["features"].push_back({{"name", "site.features[1]"},
                                   {"kind", "block"},
                                   {"x_m", {-2.0, 8.0}},
                                   {"y_m", {-16.0, -8.0}},
                                   {"depth_m", {1.0, 2.0}}});
  CHECK(report::foundation_under(r, 3, 12) == "site.features[0]");
  CHECK(report::foundation_under(r, 3, 6).empty());
  CHECK(report::foundation_under(r, 3, -12).empty());
  CHECK_THAT(report::buildings_assumption(r), Catch::Contains("1 block at the surface"));
}

TEST_CASE("report: each level's step under local time stepping, nothing without it") {
  json r = record(true, true, true);
  CHECK_THAT(soil_model(r), !Catch::Contains("Local time stepping"));
  r["time"]["levels"] = {
      {{"step_s", 5.76e-5}, {"elements", 1098}},
      {{"step_s", 5.76e-6}, {"elements", 165}, {"substeps", 10}, {"evaluated_each_substep", 309}}};
  CHECK_THAT(soil_model(r), Catch::Contains("1098 elements step 5.76e-05 s, 165 stiff ones "
                                            "5.76e-06 s (10 substeps; 309 evaluated at each)"));
}

TEST_CASE("report: the stiff elements stepped implicitly, their step and their own limit") {
  json r = record(true, true, true);
  CHECK_THAT(soil_model(r), !Catch::Contains("implicitly"));
  r["time"]["time_step_s"] = 6.36e-4;
  r["time"]["stable_time_step_s"] = 6.06e-6;
  r["time"]["implicit"] = {{"elements", 306}, {"of_elements", 1263}, {"unknowns", 65774}};
  CHECK_THAT(soil_model(r), Catch::Contains("Stiff elements stepped implicitly: 306 of 1263 (the "
                                            "trapezoidal rule, at the step of the others, 0.000636 "
                                            "s; their own explicit limit 6.06e-06 s)"));
}

TEST_CASE("report: receivers by reciprocity named with their file's origin, nothing stepped") {
  json r = record(true, true, true);
  CHECK_THAT(soil_model(r), !Catch::Contains("reciprocity"));
  r["transfer"] = {{"file", "t.tf"},     {"key", "0"},         {"reused", true}, {"window_s", 1.5},
                   {"recorded_s", 0.75}, {"strip_nodes", 125}, {"impulses", 12}, {"bins", 300}};
  CHECK_THAT(soil_model(r), Catch::Contains("Receivers by reciprocity: the ground's transfer "
                                            "functions (12 receiver impulses, 0.75 s at most, on "
                                            "125 surface nodes of the road; read from an earlier"));
  r["transfer"]["reused"] = false;
  CHECK_THAT(soil_model(r), Catch::Contains("computed by this run"));
}

TEST_CASE("report: the insertion loss in decibels, positive where the feature reduces motion") {
  CHECK(report::insertion_loss_db(1.0, 10.0) == Approx(20.0));
  CHECK(report::insertion_loss_db(2.0, 1.0) == Approx(-6.0206));
  CHECK(report::insertion_loss_db(0.0, 0.0) == 0.0);
}
