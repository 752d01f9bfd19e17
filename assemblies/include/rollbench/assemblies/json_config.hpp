// rollbench — JSON forms of ModelSpec, PrepConfig and CaseConfig (schema: assemblies/README.md).
// The keys of the configs and of CurveRow are their fields() lists (fields.hpp); unknown keys are
// errors that list the valid ones, wrong types and values out of range errors that name the
// field, the value and the allowed range. to_json then *_from_json gives the config back.
#pragma once

#include <nlohmann/json.hpp>

#include "rollbench/assemblies/assemblies.hpp"

namespace rollbench::assemblies {

ModelSpec model_spec_from_json(const nlohmann::json& j, const std::string& what = "model");
PrepConfig prep_config_from_json(const nlohmann::json& j);
CaseConfig case_config_from_json(const nlohmann::json& j);
nlohmann::json to_json(const ModelSpec& m);
nlohmann::json to_json(const PrepConfig& c);
nlohmann::json to_json(const CaseConfig& c);
nlohmann::json to_json(const CurveRow& r);
nlohmann::json to_json(const Timing& t);

}  // namespace rollbench::assemblies
