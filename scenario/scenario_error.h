#pragma once
// A scenario that can't be used: the message names where (file:line:column, or the --set
// override) and which key path is at fault.
#include <stdexcept>
#include <string>

namespace testbed::scenario {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string where, std::string key_path, const std::string& message)
      : std::runtime_error(where + ": " + (key_path.empty() ? "" : key_path + ": ") + message),
        where_(std::move(where)),
        key_path_(std::move(key_path)) {}

  const std::string& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }

 private:
  std::string where_;
  std::string key_path_;
};

}  // namespace testbed::scenario
