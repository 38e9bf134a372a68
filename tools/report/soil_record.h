#pragma once
// What the report says of the soil run, all of it from soilfe's record of that run
// (run_record.json): the soil model's table, the check that the soil results came from the
// report's load file, and the assumptions that depend on the border, damping and site used.
#include <nlohmann/json.hpp>
#include <string>

namespace report {

// Throws std::invalid_argument when the record is missing or unreadable.
nlohmann::json read_soil_record(const std::string& soil_folder);
void write_soil_model(std::ostream& out, const nlohmann::json& record, const std::string& site);
// Throws std::invalid_argument unless one of the record's load cases is `loads` (by checksum).
void check_same_run(const std::string& loads, const std::string& soil_folder,
                    const nlohmann::json& record);
std::string border_assumption(const nlohmann::json& border);
std::string resolution_assumption(const nlohmann::json& record);
std::string damping_assumption(const nlohmann::json& damping);
// The road: its pavement's layers where the run gave them (site.pavement), else the loads on
// the soil. The ground's geometry: free field, or the foundations (surface blocks) in it.
std::string pavement_assumption(const nlohmann::json& site);
std::string buildings_assumption(const nlohmann::json& record);
// The block at the surface (a foundation slab or footing, site.features) under (x, y), by its
// name in the run file; empty where there is none.
std::string foundation_under(const nlohmann::json& record, double x, double y);

}  // namespace report
