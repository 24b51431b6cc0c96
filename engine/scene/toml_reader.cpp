#include "engine/scene/toml_reader.hpp"

#include <toml++/toml.h>

#include <cmath>

#include "algorithms/common/error.hpp"
#include "engine/io/csv.hpp"

namespace tactus::scene {

namespace {
std::string num(double v) { return io::format_number(v); }
std::string range(double lo, double hi) { return num(lo) + " .. " + num(hi); }
}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

const toml::node* TomlTable::get(std::string_view key) const { return table_->get(key); }

std::string TomlTable::where(const toml::node* node) const {
  const auto& src = (node != nullptr) ? node->source() : table_->source();
  if (src.begin.line > 0) return file_ + ":" + std::to_string(src.begin.line);
  return file_;
}

std::string TomlTable::field(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlTable::fail(std::string_view key, const std::string& what) const {
  throw InputError(where(get(key)) + ": field '" + field(key) + "': " + what);
}

void TomlTable::fail_here(const std::string& what) const {
  throw InputError(where(nullptr) + ": " + (path_.empty() ? "" : "[" + path_ + "]: ") + what);
}

bool TomlTable::has(std::string_view key) const { return get(key) != nullptr; }

double TomlTable::number(std::string_view key, double lo, double hi) const {
  const toml::node* n = get(key);
  if (n == nullptr) fail(key, "missing; expected a number in " + range(lo, hi));
  std::optional<double> v;
  if (n->is_floating_point()) v = n->as_floating_point()->get();
  else if (n->is_integer()) v = static_cast<double>(n->as_integer()->get());
  if (!v) fail(key, "expected a number in " + range(lo, hi));
  if (!std::isfinite(*v) || *v < lo || *v > hi) {
    fail(key, num(*v) + " is out of range; allowed: " + range(lo, hi));
  }
  return *v;
}

double TomlTable::number_or(std::string_view key, double fallback, double lo, double hi) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

long long TomlTable::integer_or(std::string_view key, long long fallback, long long lo,
                                long long hi) const {
  const toml::node* n = get(key);
  if (n == nullptr) return fallback;
  if (!n->is_integer()) fail(key, "expected an integer in " + std::to_string(lo) + " .. " + std::to_string(hi));
  const long long v = n->as_integer()->get();
  if (v < lo || v > hi) {
    fail(key, std::to_string(v) + " is out of range; allowed: " + std::to_string(lo) + " .. " +
                  std::to_string(hi));
  }
  return v;
}

bool TomlTable::boolean_or(std::string_view key, bool fallback) const {
  const toml::node* n = get(key);
  if (n == nullptr) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false");
  return n->as_boolean()->get();
}

std::string TomlTable::string(std::string_view key) const {
  const toml::node* n = get(key);
  if (n == nullptr) fail(key, "missing; expected a string");
  if (!n->is_string()) fail(key, "expected a string");
  return n->as_string()->get();
}

std::string TomlTable::string_or(std::string_view key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

std::string TomlTable::choice_or(std::string_view key, const std::vector<std::string>& allowed,
                                 std::string fallback) const {
  if (!has(key)) return fallback;
  const std::string v = string(key);
  for (const auto& a : allowed) {
    if (a == v) return v;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, "\"" + v + "\" is not allowed; choose one of " + list);
}

Eigen::VectorXd TomlTable::numbers(std::string_view key, int count, double lo, double hi) const {
  const toml::node* n = get(key);
  const std::string expect = "expected an array of " + std::to_string(count) + " numbers in " + range(lo, hi);
  if (n == nullptr) fail(key, "missing; " + expect);
  const toml::array* arr = n->as_array();
  if (arr == nullptr || static_cast<int>(arr->size()) != count) fail(key, expect);
  Eigen::VectorXd out(count);
  for (int i = 0; i < count; ++i) {
    const toml::node& e = *arr->get(static_cast<std::size_t>(i));
    std::optional<double> v;
    if (e.is_floating_point()) v = e.as_floating_point()->get();
    else if (e.is_integer()) v = static_cast<double>(e.as_integer()->get());
    if (!v) fail(key, expect);
    if (!std::isfinite(*v) || *v < lo || *v > hi) {
      fail(key, "element " + std::to_string(i + 1) + " (" + num(*v) + ") is out of range; allowed: " +
                    range(lo, hi));
    }
    out[i] = *v;
  }
  return out;
}

Eigen::Vector2d TomlTable::vec2_or(std::string_view key, Eigen::Vector2d fallback, double lo,
                                   double hi) const {
  return has(key) ? Eigen::Vector2d(numbers(key, 2, lo, hi)) : fallback;
}

Eigen::Vector3d TomlTable::vec3_or(std::string_view key, Eigen::Vector3d fallback, double lo,
                                   double hi) const {
  return has(key) ? Eigen::Vector3d(numbers(key, 3, lo, hi)) : fallback;
}

std::vector<Eigen::Vector3d> TomlTable::points(std::string_view key, double lo, double hi) const {
  const toml::node* n = get(key);
  if (n == nullptr) fail(key, "missing; expected an array of [x, y, z] points");
  const toml::array* arr = n->as_array();
  if (arr == nullptr) fail(key, "expected an array of [x, y, z] points");
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::array* p = arr->get(i)->as_array();
    if (p == nullptr || p->size() != 3) {
      fail(key, "point " + std::to_string(i + 1) + " is not an array of 3 numbers");
    }
    Eigen::Vector3d v;
    for (std::size_t k = 0; k < 3; ++k) {
      const toml::node& e = *p->get(k);
      std::optional<double> d;
      if (e.is_floating_point()) d = e.as_floating_point()->get();
      else if (e.is_integer()) d = static_cast<double>(e.as_integer()->get());
      if (!d || !std::isfinite(*d) || *d < lo || *d > hi) {
        fail(key, "point " + std::to_string(i + 1) + ": coordinates must be numbers in " + range(lo, hi));
      }
      v[static_cast<Eigen::Index>(k)] = *d;
    }
    out.push_back(v);
  }
  return out;
}

std::optional<TomlTable> TomlTable::table(std::string_view key) const {
  const toml::node* n = get(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_table()) fail(key, "expected a table ([" + field(key) + "])");
  return TomlTable(*n->as_table(), file_, field(key));
}

std::vector<TomlTable> TomlTable::tables(std::string_view key) const {
  std::vector<TomlTable> out;
  const toml::node* n = get(key);
  if (n == nullptr) return out;
  const toml::array* arr = n->as_array();
  if (arr == nullptr) fail(key, "expected an array of tables ([[" + field(key) + "]])");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = arr->get(i)->as_table();
    if (t == nullptr) fail(key, "element " + std::to_string(i + 1) + " is not a table");
    out.emplace_back(*t, file_, field(key) + "[" + std::to_string(i + 1) + "]");
  }
  return out;
}

void TomlTable::allow_only(const std::vector<std::string>& keys) const {
  for (const auto& [k, node] : *table_) {
    bool ok = false;
    for (const auto& a : keys) {
      if (a == k.str()) ok = true;
    }
    if (!ok) {
      std::string list;
      for (const auto& a : keys) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where(&node) + ": unknown field '" + field(k.str()) + "' (allowed here: " + list + ")");
    }
  }
}

struct TomlDocument::Impl {
  toml::table table;
  std::string file;
};

TomlDocument::TomlDocument(const std::string& text, const std::string& file) : impl_(new Impl) {
  impl_->file = file;
  try {
    impl_->table = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    delete impl_;
    impl_ = nullptr;
    throw InputError(file + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
}

TomlDocument::~TomlDocument() { delete impl_; }

TomlTable TomlDocument::root() const { return TomlTable(impl_->table, impl_->file, ""); }

}  // namespace tactus::scene
