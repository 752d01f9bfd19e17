// rollbench sweep — result files that are never read half-written, and tidy CSV.
//
// Every result file is written under a temporary name in the same folder and renamed onto its
// final name (POSIX rename(2) is atomic within one file system), so a reader sees either the
// whole file or no file. A sweep case counts as finished only when its final `result.json`
// exists; that file is written last.
//
// CSV: one header line of snake_case column names, one row per observation, numbers printed
// with 10 significant digits ("%.10g"), text fields never quoted (the sweep's text values are
// registry names and status words, which contain no comma). Units of every column are listed in
// the `units.csv` data dictionary the sweep writes beside the tables.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "rollbench/util/atomic_file.hpp"
#include "rollbench/util/format.hpp"

namespace rollbench::sweep {

namespace fs = std::filesystem;

// The project's atomic writer and its temporary names (rollbench/util/atomic_file.hpp).
using rollbench::temporary_name;
using rollbench::write_file_atomic;

std::string read_file(const fs::path& path);

// A JSON file of a sweep folder (a case's result.json, shard.json), parsed; a file that is not
// valid JSON (truncated, corrupt) is a std::runtime_error naming the file and what to do.
nlohmann::json read_json_file(const fs::path& path);

// A case's result.json, parsed and checked: "status", "message" strings, "wall_seconds" a
// number, "steps", "n_particles" whole numbers; a missing or mistyped key is a
// std::runtime_error naming the file, the key, its value and what is allowed. A result.json
// that carries "checksum" (every one this rollbench writes; results written before it carry
// none) must match result_checksum, else it is refused as corrupt.
nlohmann::json read_result_json(const fs::path& path);

// The checksum of a result.json: FNV-1a 64 (rollbench/util/checksum.hpp) of its compact JSON
// text with the keys sorted and without "checksum" and "wall_seconds" (the run's measured cost,
// which depends on the machine: merges and shard comparisons ignore it), as 16 hex digits.
std::string result_checksum(const nlohmann::json& result);

// The text of a case's curve file (curve.csv, hold.csv), checked against the result's
// "<key>" checksum (curve_checksum, hold_checksum) when the result carries one; a mismatch is
// a std::runtime_error naming both files.
std::string read_checked_curve(const fs::path& curve, const nlohmann::json& result, const char* key,
                               const fs::path& result_file);

// An exclusive lock on a sweep folder for the lifetime of the object: flock(2) on the folder
// itself, so there is no lock file to leave behind and the kernel releases the lock when the
// process ends (even by SIGKILL). A folder another rollbench process holds (a running sweep or
// merge) is refused with std::runtime_error naming it. The folder is created if absent.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

// A number as the CSV files print it: "%.10g"; NaN as "nan", ±Inf as "inf"/"-inf"
// (rollbench/util/format.hpp at kTableDigits).
inline std::string num(double v) { return format_number(v, kTableDigits); }

// A table in memory: named columns, rows of cells.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  // Add a row; its length must equal the number of columns (std::logic_error otherwise).
  void add(std::vector<std::string> row);
  std::string to_string() const;
  // Index of a column; std::runtime_error naming the column and the file's columns if absent.
  std::size_t index(std::string_view column) const;
  std::vector<double> numbers(std::string_view column) const;
  std::vector<std::string> text(std::string_view column) const;
};

// Parse a CSV written by CsvTable::to_string (header line, comma-separated cells).
CsvTable parse_csv(std::string_view text, const std::string& origin);
CsvTable read_csv(const fs::path& path);

// Parse a number cell ("nan", "inf" accepted); std::runtime_error naming origin and cell.
double parse_number(std::string_view cell, const std::string& origin);

}  // namespace rollbench::sweep
