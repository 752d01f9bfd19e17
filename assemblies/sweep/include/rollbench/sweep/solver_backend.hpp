// rollbench sweep — the CaseBackend that runs the assembly solver (rollbench::assemblies).
//
// Each case: the (state, psd) sample loaded from its file, Lees–Edwards simple shear under the
// normal-stress servo at the case's inertial number, the model's laws built through the
// registry (model_spec below), one thread per case, one LAMMPS dump at the end.
#pragma once

#include <memory>
#include <string>

#include "rollbench/assemblies/assemblies.hpp"
#include "rollbench/sweep/runner.hpp"

namespace rollbench::sweep {

// The contact model of a case: the preset's normal law set up by its trait for two particles
// of the mean radius (k_n = κ P, 2D: P in N/m; restitution e), the default tangential law
// (k_t = kt_over_kn k_n, friction `friction`), the rolling model `rolling` (a model entry, as
// parse_model reads it) with rolling_params(), no twisting.
assemblies::ModelSpec model_spec(const Preset& p, const std::string& rolling, double mean_radius, double friction);

std::unique_ptr<CaseBackend> make_solver_backend();

}  // namespace rollbench::sweep
