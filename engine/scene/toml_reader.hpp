#pragma once
// Reading human-written TOML files (scenes, objects) with messages that name the file, the line and
// the field, the value found and the values allowed. Unknown keys are errors, so a typo never
// silently falls back to a default.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toml {
inline namespace v3 {
class table;
class node;
}  // namespace v3
}  // namespace toml

namespace tactus::scene {

class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string file, std::string path);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key, double lo, double hi) const;
  [[nodiscard]] double number_or(std::string_view key, double fallback, double lo, double hi) const;
  [[nodiscard]] long long integer_or(std::string_view key, long long fallback, long long lo,
                                     long long hi) const;
  [[nodiscard]] bool boolean_or(std::string_view key, bool fallback) const;
  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::string string_or(std::string_view key, std::string fallback) const;
  [[nodiscard]] std::string choice_or(std::string_view key, const std::vector<std::string>& allowed,
                                      std::string fallback) const;
  // Fixed-length arrays of numbers, each element within [lo, hi].
  [[nodiscard]] Eigen::VectorXd numbers(std::string_view key, int count, double lo, double hi) const;
  [[nodiscard]] Eigen::Vector2d vec2_or(std::string_view key, Eigen::Vector2d fallback, double lo,
                                        double hi) const;
  [[nodiscard]] Eigen::Vector3d vec3_or(std::string_view key, Eigen::Vector3d fallback, double lo,
                                        double hi) const;
  // An array of [x, y, z] triples (e.g. convex hull points).
  [[nodiscard]] std::vector<Eigen::Vector3d> points(std::string_view key, double lo, double hi) const;

  [[nodiscard]] std::optional<TomlTable> table(std::string_view key) const;
  [[nodiscard]] std::vector<TomlTable> tables(std::string_view key) const;  // [[key]] arrays

  void allow_only(const std::vector<std::string>& keys) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  [[nodiscard]] const toml::node* get(std::string_view key) const;
  [[nodiscard]] std::string where(const toml::node* node) const;
  [[nodiscard]] std::string field(std::string_view key) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;  // dotted path of this table, "" for the root
};

// Parses a TOML document and calls `read` on its root table. `text` is the file's content, `file`
// names it in messages. Syntax errors become InputError with the line and column.
class TomlDocument {
 public:
  TomlDocument(const std::string& text, const std::string& file);
  ~TomlDocument();
  TomlDocument(const TomlDocument&) = delete;
  TomlDocument& operator=(const TomlDocument&) = delete;
  [[nodiscard]] TomlTable root() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace tactus::scene
