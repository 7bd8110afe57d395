// JSON text that is always valid UTF-8: names from the file system (a config file's stem, a path in
// a reason) need not be, and nlohmann::json refuses to write invalid UTF-8. Invalid bytes become
// '?', so a summary is always written.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace mpslab {

// A number for a summary: JSON has no NaN or infinity, so a value that is not finite is null.
inline nlohmann::json json_number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

inline std::string valid_utf8(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const std::size_t n = c < 0x80           ? 1
                          : (c >> 5) == 0x6  ? 2
                          : (c >> 4) == 0xe  ? 3
                          : (c >> 3) == 0x1e ? 4
                                             : 0;
    bool ok = n > 0 && i + n <= s.size() && !(n == 2 && c < 0xc2);
    for (std::size_t k = 1; ok && k < n; ++k)
      ok = (static_cast<unsigned char>(s[i + k]) >> 6) == 0x2;
    if (ok) {
      out.append(s, i, n);
      i += n;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

// Every string (and key) of j, made valid UTF-8.
inline nlohmann::json valid_utf8(const nlohmann::json& j) {
  if (j.is_string())
    return valid_utf8(j.get<std::string>());
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      out[valid_utf8(it.key())] = valid_utf8(it.value());
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : j)
      out.push_back(valid_utf8(x));
    return out;
  }
  return j;
}

} // namespace mpslab
