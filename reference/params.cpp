#include "reference/params.hpp"

#include <cmath>

namespace sphconv::reference {

const Value& ParamReader::get(const std::string& key) const {
  auto it = p_.find(key);
  if (it == p_.end()) throw ParameterError(key, "a value (required)");
  used_.insert(key);
  return it->second;
}

double ParamReader::number(const std::string& key) const {
  const Value& v = get(key);
  if (auto d = std::get_if<double>(&v)) {
    if (!std::isfinite(*d)) throw ParameterError(key, "a finite number");
    return *d;
  }
  throw ParameterError(key, "a number");
}

double ParamReader::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double ParamReader::positive(const std::string& key, double fallback) const {
  const double v = number(key, fallback);
  if (!(v > 0.0)) throw ParameterError(key, "a number > 0");
  return v;
}

std::vector<double> ParamReader::vector(const std::string& key) const {
  const Value& v = get(key);
  if (auto d = std::get_if<std::vector<double>>(&v)) {
    for (double x : *d)
      if (!std::isfinite(x)) throw ParameterError(key, "finite numbers");
    return *d;
  }
  if (auto d = std::get_if<double>(&v)) return {*d};
  throw ParameterError(key, "an array of numbers");
}

std::vector<double> ParamReader::vector(const std::string& key, int n) const {
  auto v = vector(key);
  if (static_cast<int>(v.size()) != n)
    throw ParameterError(key, "an array of " + std::to_string(n) + " numbers");
  return v;
}

std::vector<double> ParamReader::vector(
    const std::string& key, int n, const std::vector<double>& fallback) const {
  return has(key) ? vector(key, n) : fallback;
}

std::string ParamReader::string(const std::string& key,
                                const std::string& fallback) const {
  if (!has(key)) return fallback;
  const Value& v = get(key);
  if (auto s = std::get_if<std::string>(&v)) return *s;
  throw ParameterError(key, "a string");
}

void ParamReader::finish() const {
  for (const auto& [key, value] : p_)
    if (!used_.count(key))
      throw ParameterError(key, "no such parameter for this kind");
}

}  // namespace sphconv::reference
