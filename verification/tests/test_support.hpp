// rollbench — helpers shared by the verification tests: run the battery for some laws and
// protocols, find a record, describe it with value, reference and error for a failure message.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "internal.hpp"
#include "rollbench/verification/battery.hpp"

namespace rollbench::verification::testing {

inline std::vector<VerdictRecord> battery(std::vector<std::string> laws, std::vector<std::string> protocols) {
  BatteryOptions o;
  o.laws = std::move(laws);
  o.protocols = std::move(protocols);
  return run_battery(o);
}

inline const VerdictRecord& find(const std::vector<VerdictRecord>& rs, const std::string& law,
                                 const std::string& protocol, const std::string& figure_start,
                                 const std::string& kind = "rolling") {
  for (const auto& r : rs)
    if (r.law == law && r.kind == kind && r.protocol == protocol && r.figure.rfind(figure_start, 0) == 0) return r;
  throw std::runtime_error("no record " + law + "/" + protocol + "/" + figure_start);
}

inline std::string describe(const VerdictRecord& r) {
  return r.law + " / " + r.protocol + " / " + r.figure + ": value " + fmt(r.value, 8) + ", reference " +
         fmt(r.reference, 8) + ", error " + fmt(r.error, 3) + " (" + r.verdict + "; " + r.note + ")";
}

// The worst verdict of a law's records in a protocol.
inline std::string cell(const std::vector<VerdictRecord>& rs, const std::string& law, const std::string& protocol,
                        const std::string& kind = "rolling") {
  std::string v;
  for (const auto& r : rs)
    if (r.law == law && r.kind == kind && r.protocol == protocol) {
      if (r.verdict == "fail") return "fail";
      if (r.verdict == "pass") v = "pass";
      if (v.empty()) v = r.verdict;
    }
  return v;
}

}  // namespace rollbench::verification::testing
