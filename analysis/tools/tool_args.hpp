// The command line of the analysis tools: each reader takes the option at
// a[i], moves i onto its value and checks it, naming the option in the error
// (std::invalid_argument; the tools print it and exit 2).
#pragma once

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace analysis::tools {

using Args = std::vector<std::string>;

inline bool is_option(const std::string& s) { return !s.empty() && s[0] == '-'; }

// the option's value
inline std::string value_arg(const Args& a, size_t& i) {
  if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs a value");
  return a[++i];
}

// ... as a finite number
inline double number_arg(const Args& a, size_t& i) {
  const std::string v = value_arg(a, i);
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(x))
    throw std::invalid_argument(a[i - 1] + ": '" + v + "' is not a number");
  return x;
}

// "A,B" -> two numbers
inline std::pair<double, double> pair_arg(const Args& a, size_t& i) {
  if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs A,B");
  const std::string v = a[++i];
  const auto comma = v.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("");
    size_t u1 = 0, u2 = 0;
    const double x = std::stod(v.substr(0, comma), &u1), y = std::stod(v.substr(comma + 1), &u2);
    if (u1 != comma || u2 != v.size() - comma - 1) throw std::invalid_argument("");
    return {x, y};
  } catch (...) {
    throw std::invalid_argument(a[i - 1] + ": expected two numbers A,B, got '" + v + "'");
  }
}

// "FROM:TO:STEP" -> the grid
inline std::vector<double> range_arg(const Args& a, size_t& i) {
  if (i + 1 >= a.size()) throw std::invalid_argument(a[i] + " needs FROM:TO:STEP");
  const std::string v = a[++i];
  double x[3];
  std::stringstream ss(v);
  std::string part;
  int k = 0;
  while (k < 3 && std::getline(ss, part, ':')) x[k++] = std::strtod(part.c_str(), nullptr);
  if (k != 3 || !(x[2] > 0) || !(x[1] >= x[0]) || (x[1] - x[0]) / x[2] > 1e5)
    throw std::invalid_argument(
        a[i - 1] + ": expected FROM:TO:STEP with STEP > 0 and TO >= FROM, got '" + v + "'");
  std::vector<double> g;
  for (int n = 0; x[0] + n * x[2] <= x[1] + 1e-9 * x[2]; ++n) g.push_back(x[0] + n * x[2]);
  return g;
}

// "NAME=VALUE" -> the two parts (what: the words of the error, "STUDY=FITS.json")
inline std::pair<std::string, std::string> assignment_arg(const std::string& s, const char* what) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(std::string("expected ") + what + ", got '" + s + "'");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

inline nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace analysis::tools
