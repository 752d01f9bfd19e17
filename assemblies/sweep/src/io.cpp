// rollbench sweep — tidy CSV (see io.hpp).
#include "rollbench/sweep/io.hpp"

#include "rollbench/util/checksum.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rollbench::sweep {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json_file(const fs::path& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + path.string() + "' is not valid JSON (" + std::to_string(text.size()) +
                             " bytes; truncated or corrupt: " + e.what() + ")");
  }
}

nlohmann::json read_result_json(const fs::path& path) {
  nlohmann::json j;
  try {
    j = read_json_file(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; delete its case folder '" + path.parent_path().string() +
                             "' and resume the sweep to compute the case again");
  }
  const auto bad = [&](const char* key, const char* allowed) {
    return std::runtime_error("case result '" + path.string() + "': '" + key + "' = " +
                              (j.is_object() && j.contains(key) ? j.at(key).dump() : std::string("(missing)")) +
                              " is not allowed; allowed " + allowed + "; delete its case folder '" +
                              path.parent_path().string() + "' and resume the sweep to compute the case again");
  };
  if (!j.is_object()) throw bad("status", "a JSON object with the case's result");
  for (const char* k : {"status", "message"})
    if (!j.contains(k) || !j.at(k).is_string()) throw bad(k, "a string");
  if (!j.contains("wall_seconds") || !j.at("wall_seconds").is_number()) throw bad("wall_seconds", "a number");
  for (const char* k : {"steps", "n_particles"})
    if (!j.contains(k) || !j.at(k).is_number_integer() || j.at(k).get<long long>() < 0) throw bad(k, "a whole number >= 0");
  if (j.contains("fast_path") && !j.at("fast_path").is_boolean()) throw bad("fast_path", "true or false");
  if (!(j.at("wall_seconds").get<double>() >= 0)) throw bad("wall_seconds", "a number >= 0");
  if (j.contains("checksum")) {
    if (!j.at("checksum").is_string()) throw bad("checksum", "16 hex digits");
    const std::string want = result_checksum(j);
    if (j.at("checksum").get<std::string>() != want)
      throw std::runtime_error("case result '" + path.string() + "' is corrupt: its checksum is " + j.at("checksum").dump() +
                               ", its contents give \"" + want + "\" (a changed file); delete its case folder '" +
                               path.parent_path().string() + "' and resume the sweep to compute the case again");
  }
  return j;
}

std::string result_checksum(const nlohmann::json& result) {
  nlohmann::json j = result;
  j.erase("checksum");
  j.erase("wall_seconds");  // the measured cost of the run, not a result: so the checksum, like
                            // everything else in result.json, depends only on (plan, case, sample)
  return checksum_hex(fnv1a64(j.dump()));
}

std::string read_checked_curve(const fs::path& curve, const nlohmann::json& result, const char* key,
                               const fs::path& result_file) {
  const std::string text = read_file(curve);
  if (result.contains(key)) {
    const std::string want = checksum_hex(fnv1a64(text));
    if (!result.at(key).is_string() || result.at(key).get<std::string>() != want)
      throw std::runtime_error("case curve '" + curve.string() + "' is corrupt: its bytes give checksum \"" + want + "\", '" +
                               result_file.string() + "' says " + result.at(key).dump() +
                               " (a changed or truncated file); delete the case folder '" + curve.parent_path().string() +
                               "' and resume the sweep to compute the case again");
  }
  return text;
}

FolderLock::FolderLock(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create folder '" + dir.string() + "': " + ec.message());
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open folder '" + dir.string() + "' to lock it: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw std::runtime_error("folder '" + dir.string() + "' is in use by another rollbench process (a sweep or a merge "
                               "writing into it); wait until it ends, or choose another --out");
    throw std::runtime_error("cannot lock folder '" + dir.string() + "': " + std::strerror(err));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

void CsvTable::add(std::vector<std::string> row) {
  if (row.size() != columns.size())
    throw std::logic_error("CSV row has " + std::to_string(row.size()) + " cells, table has " +
                           std::to_string(columns.size()) + " columns");
  rows.push_back(std::move(row));
}

std::string CsvTable::to_string() const {
  std::string s;
  for (std::size_t i = 0; i < columns.size(); ++i) s += (i ? "," : "") + columns[i];
  s += "\n";
  for (const auto& r : rows) {
    for (std::size_t i = 0; i < r.size(); ++i) s += (i ? "," : "") + r[i];
    s += "\n";
  }
  return s;
}

std::size_t CsvTable::index(std::string_view column) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == column) return i;
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
  throw std::runtime_error("CSV has no column '" + std::string(column) + "' (columns: " + have + ")");
}

std::vector<double> CsvTable::numbers(std::string_view column) const {
  const std::size_t k = index(column);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(parse_number(r[k], std::string(column)));
  return out;
}

std::vector<std::string> CsvTable::text(std::string_view column) const {
  const std::size_t k = index(column);
  std::vector<std::string> out;
  for (const auto& r : rows) out.push_back(r[k]);
  return out;
}

double parse_number(std::string_view cell, const std::string& origin) {
  if (cell == "nan" || cell == "-nan") return std::nan("");
  if (cell == "inf") return HUGE_VAL;
  if (cell == "-inf") return -HUGE_VAL;
  const std::string s(cell);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size())
    throw std::runtime_error(origin + ": '" + s + "' is not a number");
  return v;
}

CsvTable parse_csv(std::string_view text, const std::string& origin) {
  CsvTable t;
  auto split = [](std::string_view line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t c = line.find(',', start);
      cells.emplace_back(line.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start));
      if (c == std::string_view::npos) break;
      start = c + 1;
    }
    return cells;
  };
  std::size_t pos = 0;
  bool header = true;
  std::size_t line_no = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = eol + 1;
    ++line_no;
    if (line.empty()) continue;
    auto cells = split(line);
    if (header) {
      t.columns = std::move(cells);
      header = false;
    } else {
      if (cells.size() != t.columns.size())
        throw std::runtime_error(origin + ": line " + std::to_string(line_no) + " has " + std::to_string(cells.size()) +
                                 " cells, header has " + std::to_string(t.columns.size()));
      t.rows.push_back(std::move(cells));
    }
  }
  if (header) throw std::runtime_error(origin + ": empty CSV (no header line)");
  return t;
}

CsvTable read_csv(const fs::path& path) { return parse_csv(read_file(path), path.string()); }

}  // namespace rollbench::sweep
