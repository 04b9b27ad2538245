#pragma once
// The strict command-line parser of every mlps_* and hps_* tool. Each option is declared with the
// variable it fills (which keeps its default when the option is absent) and, for numbers, the
// range allowed. A typo must not silently become a default or a 0 (std::atoi("ten") == 0): an
// unknown option, a missing value, a value that is not entirely a number or lies outside its range,
// a single-valued option given twice, or a required option left out is a UsageError naming the
// option, the value and what is allowed.
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mlps_sim {

class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class CommandLine {
 public:
  // `usage`: the whole usage text, printed with an error and for --help.
  CommandLine(std::string program, std::string usage);

  // --name VALUE. A value that starts with "--" is taken for a forgotten value, not a value.
  void text(const std::string& name, std::string* out, bool required = false);
  // --name VALUE, repeatable; values are appended in order.
  void texts(const std::string& name, std::vector<std::string>* out);
  // --name VALUE, repeatable; each value in order goes to `parse`, whose UsageError is reported
  // like the parser's own (e.g. a structured value such as NAME=T).
  void each(const std::string& name, std::function<void(const std::string& value)> parse);
  // --name (no value): sets *out to true.
  void flag(const std::string& name, bool* out);
  // --name NUMBER in [min, max]. T: int, long, long long, unsigned long long or double.
  template <typename T>
  void number(const std::string& name, T* out, T min = std::numeric_limits<T>::lowest(),
              T max = std::numeric_limits<T>::max(), bool required = false);

  // Throws UsageError. Returns false for --help / -h (nothing else is then checked).
  bool parse(int argc, const char* const* argv);
  // What a tool's main calls: nullopt to go on, or the exit status to return now (0 after
  // printing the usage for --help; 2 after printing "<program>: <error>" and the usage).
  std::optional<int> parseOrExitStatus(int argc, const char* const* argv);

  const std::string& usage() const { return usage_; }

 private:
  struct Option {
    std::string name;
    bool takes_value = true;
    bool required = false;
    bool repeatable = false;
    std::function<void(const std::string& value)> set;
    bool seen = false;
  };
  void add(Option option);

  std::string program_, usage_;
  std::vector<Option> options_;
};

// Parses all of `value` as a T in [min, max]; the UsageError names `option`.
template <typename T>
T parseNumber(const std::string& option, const std::string& value, T min, T max);

}  // namespace mlps_sim
