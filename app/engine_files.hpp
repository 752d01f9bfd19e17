// rollbench export / import: the files of an exported case folder and the columns of the
// engine's curve file (written by the deck's fix ave/time, read back by `rollbench import`).
// Source: app/cmd_export.cpp (what each column is), app/cmd_import.cpp (how it is read).
// Units: SI; 2D per unit depth (stresses N/m, volumes m²).
#pragma once

#include <array>
#include <string_view>

namespace rollbench::app {

inline constexpr const char* kEngineDataFile = "packing.data";  // LAMMPS data file, atom_style sphere
inline constexpr const char* kEngineDeckFile = "in.rollbench";  // the engine's input deck
inline constexpr const char* kEngineLogFile = "log.rollbench";  // the engine's log (-log)
inline constexpr const char* kEngineCurveFile = "curve.engine.txt";  // fix ave/time rows
inline constexpr const char* kExportMetaFile = "rollbench_export.json";  // the case as exported (written last)
inline constexpr int kExportFormat = 1;

// The curve file's columns after TimeStep, in order (the deck's variables without "v_"): time
// s, Z (pairs and wall contacts), cell volume, the symmetric stress (compressive positive, Pa),
// tau = −σ_xg, −σ_gx, σ_gg, mean spin about the vorticity axis (rad/s), translational kinetic
// energy (J).
inline constexpr std::array<std::string_view, 14> kEngineColumns{
    "rb_time", "rb_Z", "rb_vol", "rb_sxx", "rb_syy", "rb_szz", "rb_sxy", "rb_sxz", "rb_syz",
    "rb_tau", "rb_taugx", "rb_sgg", "rb_spin", "rb_ke"};

}  // namespace rollbench::app
