// rollbench — `rollbench verify --params`: a user's file read and refused with messages that
// name the key, the value and what is allowed; the battery on the user's contact compared with
// the closed forms evaluated here from the file's own numbers (docs/battery.md §B, §F).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"

namespace rollbench::verification {
namespace {

using testing::describe;
using testing::find;

UserCase parse(const std::string& text) { return parse_user_case(text, "user.json"); }

// The message of the refusal of `text`, or "" if it was accepted.
std::string refusal(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void expect_mentions(const std::string& message, std::initializer_list<const char*> parts) {
  ASSERT_FALSE(message.empty()) << "the file was accepted";
  for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing from: " << message;
}

TEST(UserCase, ReadsTheFileAndKeepsTheDefaultsOfWhatItDoesNotSay) {
  const UserCase u = parse(R"({"law": "epsd", "params": {"mu_r": 0.05}, "radius": 0.002, "density": 2650})");
  EXPECT_EQ(u.law, "epsd");
  EXPECT_EQ(u.kind, "rolling");
  EXPECT_EQ(u.params.at("mu_r"), 0.05);
  EXPECT_EQ(u.radius, 0.002);
  EXPECT_EQ(u.density, 2650);
  EXPECT_EQ(u.k_n, UserCase{}.k_n);
  // a twisting-only name needs no kind
  EXPECT_EQ(parse(R"({"law": "marshall_twist"})").kind, "twisting");
  // params.json holds every parameter, so that the run can be repeated from it alone
  const auto j = nlohmann::json::parse(user_case_json(u));
  EXPECT_EQ(j["params"]["c"].get<double>(), 2.25);
  EXPECT_EQ(j["radius"].get<double>(), 0.002);
  EXPECT_TRUE(std::isfinite(j["dt"].get<double>()));
  const UserCase again = parse(j.dump());
  EXPECT_EQ(again.params.at("c"), 2.25);
  EXPECT_EQ(again.dt, j["dt"].get<double>());
}

TEST(UserCase, RefusesBadInputNamingKeyValueAndAllowed) {
  expect_mentions(refusal(R"({"law": "epsd", "mu": -1})"), {"user.json", "'mu'", "-1", "allowed", "> 0"});
  expect_mentions(refusal(R"({"law": "epsd", "radius": "big"})"), {"'radius'", "\"big\"", "> 0"});
  expect_mentions(refusal(R"({"law": "epsd", "restitution": 1.5})"), {"'restitution'", "1.5", "(0, 1]"});
  expect_mentions(refusal(R"({"law": "epsd", "radious": 0.01})"), {"'radious'", "unknown key", "radius"});
  expect_mentions(refusal(R"({"params": {}})"), {"'law' is missing"});
  expect_mentions(refusal(R"({"law": "epsdd"})"), {"'law'", "epsdd", "epsd"});
  expect_mentions(refusal(R"({"law": "none"})"), {"both a rolling and a twisting law", "'kind'"});
  expect_mentions(refusal(R"({"law": "epsd", "kind": "twisting"})"), {"'law'", "twisting law", "marshall_twist"});
  // the law's own ranges and names
  expect_mentions(refusal(R"({"law": "epsd", "params": {"mu_r": -0.1}})"), {"'params'", "mu_r", "-0.1", "[0, inf)"});
  expect_mentions(refusal(R"({"law": "epsd", "params": {"k_r": 1}})"), {"'params'", "unknown parameter 'k_r'", "mu_r"});
  expect_mentions(refusal(R"({"law": "epsd", "params": {"mu_r": true}})"), {"'params.mu_r'", "true"});
  // Δt above t_c/10 of the file's sphere (m = 8.88e-5 kg, k_n = 5e4 N/m: t_c = 1.324e-4 s)
  expect_mentions(refusal(R"({"law": "epsd", "radius": 0.002, "density": 2650, "k_n": 5e4, "dt": 5e-5})"),
                  {"'dt'", "5e-05", "t_c/10", "1.32397e-05"});
  // a spring so soft that the sphere sinks in: m g/k_n = 0.13 R
  expect_mentions(refusal(R"({"law": "epsd", "k_n": 30})"), {"'k_n'", "30", "0.05 R"});
  expect_mentions(refusal("{\"law\": \"epsd\""), {"user.json", "not a JSON document"});
  expect_mentions(refusal("[1, 2]"), {"(document)", "an object"});
}

// The user's constant-torque law on the user's sphere: the battery's stop time and distance are
// those of a sphere decelerated by (5/7) μ_r g, with μ_r and g the file's (t = v0/(5/7 μ_r g),
// x = v0²/(2 (5/7) μ_r g)). The battery measures μ_r from the law's limit at the wall, so this
// checks the user's numbers reach every part of the run. Tolerance: the battery's own (1 %).
TEST(UserCase, ConstantTorqueBallStopsAtTheClosedFormOfTheUsersNumbers) {
  const double mu_r = 0.04, g = 9.81, v0 = 0.5;
  BatteryOptions o;
  o.protocols = {"ball_stop"};
  o.user = parse(R"({"law": "constant_directional_torque", "params": {"mu_r": 0.04}, "radius": 0.003,
                     "density": 7800, "k_n": 2e5, "mu": 0.3, "v0": 0.5})");
  const auto rs = run_battery(o);
  const auto& t = find(rs, "constant_directional_torque", "ball_stop", "stop time, sphere");
  const double t_ref = v0 / (5.0 / 7.0 * mu_r * g);
  EXPECT_NEAR(t.reference, t_ref, 1e-3 * t_ref) << describe(t);
  EXPECT_NEAR(t.value, t_ref, 1e-2 * t_ref) << describe(t);
  EXPECT_EQ(t.verdict, "pass") << describe(t);
}

// An elastic–plastic law with the user's parameters holds the user's sphere on an incline of
// tan β = μ_r/2 (docs/battery.md §B); the static rotation is the file's m g R sin β over the
// law's angular stiffness k_r R*² = c k_n μ_r² R*², evaluated here. With a rolling dashpot
// (η_r = 0.3) the sphere comes to rest there. (Without one it rocks about that rotation, RMS spin
// 0.039 rad/s, and the window mean is 2.5 % off it: the battery's 2 % says fail; measured.)
TEST(UserCase, EpsdHoldsTheUsersSphereOnAnIncline) {
  BatteryOptions o;
  o.protocols = {"incline_hold"};
  o.user = parse(R"({"law": "epsd", "params": {"mu_r": 0.08, "c": 3, "eta_r": 0.3}, "radius": 0.005, "density": 2650,
                     "k_n": 1e5, "mu": 0.5})");
  const auto rs = run_battery(o);
  const auto& held = find(rs, "epsd", "incline_hold", "static rotation");
  const double R = 0.005, m = 4.0 / 3.0 * M_PI * R * R * R * 2650, delta0 = m * 9.81 / 1e5, a = R - delta0;
  const double beta = std::atan(0.5 * 0.08);
  const double theta = m * 9.81 * R * std::sin(beta) / (3.0 * 1e5 * 0.08 * 0.08 * a * a);
  EXPECT_NEAR(held.reference, theta, 2e-3 * theta) << describe(held);
  EXPECT_EQ(testing::cell(rs, "epsd", "incline_hold"), "pass") << describe(held);
}

// A user run does not leak into the next battery run: the default contact is back.
TEST(UserCase, TheBatteryContactIsRestoredAfterAUserRun) {
  const auto before = testing::battery({"epsd"}, {"ball_stop"});
  BatteryOptions o;
  o.protocols = {"ball_stop"};
  o.user = parse(R"({"law": "epsd", "radius": 0.002, "density": 2650, "k_n": 5e4})");
  const auto user = run_battery(o);
  const auto after = testing::battery({"epsd"}, {"ball_stop"});
  ASSERT_EQ(before.size(), after.size());
  for (std::size_t k = 0; k < before.size(); ++k) EXPECT_EQ(before[k].value, after[k].value) << before[k].figure;
  // and the user's contact did change the figures (another sphere, another stop time)
  EXPECT_NE(find(user, "epsd", "ball_stop", "stop time, sphere").reference,
            find(before, "epsd", "ball_stop", "stop time, sphere").reference);
}

}  // namespace
}  // namespace rollbench::verification
