#include "mlps_sim/common/command_line.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <type_traits>
#include <utility>

namespace mlps_sim {
namespace {

bool looksLikeOption(const std::string& value) { return value.rfind("--", 0) == 0; }

template <typename T>
std::string allowedText(T min, T max) {
  std::ostringstream s;
  s << (std::is_integral<T>::value ? "an integer" : "a number");
  const bool no_min = min == std::numeric_limits<T>::lowest();
  const bool no_max = max == std::numeric_limits<T>::max();
  if (no_min && no_max) return s.str();
  if (no_max)
    s << " >= " << min;
  else if (no_min)
    s << " <= " << max;
  else
    s << " in [" << min << ", " << max << "]";
  return s.str();
}

// Reads the whole of `value` as T; false for trailing characters, overflow or a sign where T has
// none (strtoull would turn "-1" into 2^64 - 1).
template <typename T>
bool readWhole(const std::string& value, T* out) {
  if (value.empty() || std::isspace(static_cast<unsigned char>(value[0]))) return false;
  const char* begin = value.c_str();
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_floating_point<T>::value) {
    const double v = std::strtod(begin, &end);
    if (!std::isfinite(v)) return false;
    *out = static_cast<T>(v);
  } else if constexpr (std::is_unsigned<T>::value) {
    if (value[0] == '-') return false;
    const unsigned long long v = std::strtoull(begin, &end, 10);
    if (v > std::numeric_limits<T>::max()) return false;
    *out = static_cast<T>(v);
  } else {
    const long long v = std::strtoll(begin, &end, 10);
    if (v < std::numeric_limits<T>::lowest() || v > std::numeric_limits<T>::max()) return false;
    *out = static_cast<T>(v);
  }
  return errno == 0 && *end == '\0';
}

}  // namespace

template <typename T>
T parseNumber(const std::string& option, const std::string& value, T min, T max) {
  T v{};
  if (!readWhole(value, &v) || v < min || v > max)
    throw UsageError(option + " '" + value + "': expected " + allowedText(min, max));
  return v;
}

CommandLine::CommandLine(std::string program, std::string usage)
    : program_(std::move(program)), usage_(std::move(usage)) {}

void CommandLine::add(Option option) {
  for (const Option& o : options_)
    if (o.name == option.name) throw std::logic_error("option " + option.name + " declared twice");
  options_.push_back(std::move(option));
}

void CommandLine::text(const std::string& name, std::string* out, bool required) {
  add({name, true, required, false, [out](const std::string& v) { *out = v; }});
}

void CommandLine::texts(const std::string& name, std::vector<std::string>* out) {
  add({name, true, false, true, [out](const std::string& v) { out->push_back(v); }});
}

void CommandLine::each(const std::string& name,
                       std::function<void(const std::string& value)> parse) {
  add({name, true, false, true, std::move(parse)});
}

void CommandLine::flag(const std::string& name, bool* out) {
  add({name, false, false, false, [out](const std::string&) { *out = true; }});
}

template <typename T>
void CommandLine::number(const std::string& name, T* out, T min, T max, bool required) {
  add({name, true, required, false,
       [=](const std::string& v) { *out = parseNumber<T>(name, v, min, max); }});
}

bool CommandLine::parse(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") return false;
    Option* option = nullptr;
    for (Option& o : options_)
      if (o.name == arg) option = &o;
    if (!option) throw UsageError("unknown option '" + arg + "'");
    if (option->seen && !option->repeatable) throw UsageError(arg + " given more than once");
    option->seen = true;
    if (!option->takes_value) {
      option->set("");
      continue;
    }
    if (i + 1 >= argc || looksLikeOption(argv[i + 1]))
      throw UsageError(arg + " needs a value" +
                       (i + 1 < argc ? std::string(" (got option '") + argv[i + 1] + "')" : ""));
    option->set(argv[++i]);
  }
  for (const Option& o : options_)
    if (o.required && !o.seen) throw UsageError(o.name + " is required");
  return true;
}

std::optional<int> CommandLine::parseOrExitStatus(int argc, const char* const* argv) {
  try {
    if (parse(argc, argv)) return std::nullopt;
    std::cout << usage_ << "\n";
    return 0;
  } catch (const UsageError& e) {
    std::cerr << program_ << ": " << e.what() << "\n" << usage_ << "\n";
    return 2;
  }
}

#define MLPS_COMMAND_LINE_NUMBER(T)                                        \
  template T parseNumber<T>(const std::string&, const std::string&, T, T); \
  template void CommandLine::number<T>(const std::string&, T*, T, T, bool);
MLPS_COMMAND_LINE_NUMBER(int)
MLPS_COMMAND_LINE_NUMBER(long)
MLPS_COMMAND_LINE_NUMBER(long long)
MLPS_COMMAND_LINE_NUMBER(unsigned long long)
MLPS_COMMAND_LINE_NUMBER(double)
#undef MLPS_COMMAND_LINE_NUMBER

}  // namespace mlps_sim
