#include "engine/io/json_fields.hpp"

#include <cmath>

#include "algorithms/common/error.hpp"

namespace tactus::io::json_fields {

namespace {
std::string kind(const Json& j) { return j.type_name(); }
}  // namespace

void require_object(const Json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object, got " + kind(j));
}

const Json& member(const Json& object, const std::string& key, const std::string& where) {
  require_object(object, where);
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(where + ": missing field '" + key + "'");
  return *it;
}

void require_known_keys(const Json& obj, const std::vector<std::string>& allowed, const std::string& where) {
  require_object(obj, where);
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown field '" + key + "' (allowed: " + list + ")");
    }
  }
}

double finite_number(const Json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(where + ": expected a number, got " + kind(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(where + ": expected a finite number");
  return v;
}

long long integer(const Json& j, long long lo, long long hi, const std::string& where) {
  if (!j.is_number_integer()) throw InputError(where + ": expected an integer, got " + kind(j));
  const long long v = j.get<long long>();
  if (v < lo || v > hi) {
    throw InputError(where + ": " + std::to_string(v) + " is out of range; allowed: " + std::to_string(lo) +
                     " .. " + std::to_string(hi));
  }
  return v;
}

std::string text(const Json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": expected a string, got " + kind(j));
  return j.get<std::string>();
}

bool boolean(const Json& j, const std::string& where) {
  if (!j.is_boolean()) throw InputError(where + ": expected true or false, got " + kind(j));
  return j.get<bool>();
}

Eigen::VectorXd vector(const Json& j, const std::string& where, Eigen::Index size) {
  if (!j.is_array()) throw InputError(where + ": expected a list of numbers, got " + kind(j));
  const auto n = static_cast<Eigen::Index>(j.size());
  if (size >= 0 && n != size) {
    throw InputError(where + ": " + std::to_string(n) + " values; expected " + std::to_string(size));
  }
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    v[i] = finite_number(j[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
  }
  return v;
}

Eigen::MatrixXd matrix(const Json& j, const std::string& where, Eigen::Index rows, Eigen::Index cols) {
  if (!j.is_array()) throw InputError(where + ": expected a list of rows, got " + kind(j));
  const auto n = static_cast<Eigen::Index>(j.size());
  if (rows >= 0 && n != rows) {
    throw InputError(where + ": " + std::to_string(n) + " rows; expected " + std::to_string(rows));
  }
  Eigen::MatrixXd m;
  for (Eigen::Index r = 0; r < n; ++r) {
    const std::string at = where + "[" + std::to_string(r) + "]";
    const Eigen::VectorXd row = vector(j[static_cast<std::size_t>(r)], at, r == 0 ? cols : m.cols());
    if (r == 0) m.resize(n, row.size());
    m.row(r) = row.transpose();
  }
  if (n == 0) m.resize(0, cols >= 0 ? cols : 0);
  return m;
}

Json vector_json(const Eigen::VectorXd& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Json matrix_json(const Eigen::MatrixXd& m) {
  Json a = Json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) a.push_back(vector_json(m.row(r).transpose()));
  return a;
}

Json parse(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error for bad syntax, out_of_range (406) for a number beyond double ("1e400").
    throw InputError(source + ": not valid JSON: " + e.what());
  }
}

void require_format(const Json& doc, const std::string& format, int version, const std::string& source) {
  const std::string got = text(member(doc, "format", source), source + ": format");
  if (got != format) {
    throw InputError(source + ": format is '" + got + "'; expected '" + format + "'");
  }
  const long long v = integer(member(doc, "version", source), 0, 1000000, source + ": version");
  if (v != version) {
    throw InputError(source + ": version " + std::to_string(v) + " is not supported; this build reads version " +
                     std::to_string(version));
  }
}

}  // namespace tactus::io::json_fields
