#pragma once
// Checked access to the fields of a JSON document: every failure throws InputError naming the
// field's path ("SKILL.json: dmp.weights[2][7]") and what was expected. Used by the loaders of
// the learning core's formats (DMPs, policies).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tactus::io::json_fields {

using Json = nlohmann::ordered_json;

const Json& member(const Json& object, const std::string& key, const std::string& where);
void require_object(const Json& j, const std::string& where);
// An object whose every key is one of `allowed`; InputError naming the unknown field and the allowed ones.
void require_known_keys(const Json& obj, const std::vector<std::string>& allowed, const std::string& where);
double finite_number(const Json& j, const std::string& where);
long long integer(const Json& j, long long lo, long long hi, const std::string& where);
std::string text(const Json& j, const std::string& where);
bool boolean(const Json& j, const std::string& where);
// A list of finite numbers; `size` >= 0 demands that many.
Eigen::VectorXd vector(const Json& j, const std::string& where, Eigen::Index size = -1);
// A list of `rows` lists of `cols` finite numbers (either may be -1: any, but all rows equal).
Eigen::MatrixXd matrix(const Json& j, const std::string& where, Eigen::Index rows = -1, Eigen::Index cols = -1);

Json vector_json(const Eigen::VectorXd& v);
Json matrix_json(const Eigen::MatrixXd& m);  // list of rows

// Parses a whole document; a syntax error becomes InputError "SOURCE: not valid JSON: ...".
Json parse(const std::string& text, const std::string& source);
// Checks the document's "format" and "version" members.
void require_format(const Json& doc, const std::string& format, int version, const std::string& source);

}  // namespace tactus::io::json_fields
