// The tools' command-line parser: a mistyped value or option is refused with a message naming it,
// never turned into a default or a 0 the run then silently uses.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "mlps_sim/common/command_line.h"

namespace mlps_sim {
namespace {

struct EvalOptions {
  std::string config;
  int episodes = 20;
  unsigned long long seed = 12345;
  double percent = 90.0;
  bool explore = false;
  std::vector<std::string> calls;
};

// An hps_eval-like command line over `o`.
CommandLine evalLine(EvalOptions* o) {
  CommandLine cli("tool", "usage: tool --config F [--episodes N] ...");
  cli.text("--config", &o->config, /*required=*/true);
  cli.number("--episodes", &o->episodes, 1);
  cli.number("--seed", &o->seed);
  cli.number("--percent", &o->percent, 0.0, 100.0);
  cli.flag("--explore", &o->explore);
  cli.texts("--call", &o->calls);
  return cli;
}

bool parse(CommandLine& cli, std::vector<const char*> args) {
  args.insert(args.begin(), "tool");
  return cli.parse(static_cast<int>(args.size()), args.data());
}

// The message of the UsageError the arguments raise ("" if none).
std::string errorOf(std::vector<const char*> args) {
  EvalOptions o;
  CommandLine cli = evalLine(&o);
  try {
    parse(cli, args);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandLine, FillsGivenOptionsAndKeepsTheDefaultsOfTheOthers) {
  EvalOptions o;
  CommandLine cli = evalLine(&o);
  ASSERT_TRUE(parse(cli, {"--config", "a.yaml", "--episodes", "5", "--call", "0:1,2", "--explore",
                          "--call", "3"}));
  EXPECT_EQ(o.config, "a.yaml");
  EXPECT_EQ(o.episodes, 5);
  EXPECT_EQ(o.seed, 12345u);
  EXPECT_DOUBLE_EQ(o.percent, 90.0);
  EXPECT_TRUE(o.explore);
  EXPECT_EQ(o.calls, (std::vector<std::string>{"0:1,2", "3"}));
}

TEST(CommandLine, RefusesAValueThatIsNotEntirelyANumberNamingOptionValueAndRange) {
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", "ten"}),
            "--episodes 'ten': expected an integer >= 1");
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", "5x"}),
            "--episodes '5x': expected an integer >= 1");
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", "2.5"}),
            "--episodes '2.5': expected an integer >= 1");
  EXPECT_EQ(errorOf({"--config", "a", "--percent", "nan"}),
            "--percent 'nan': expected a number in [0, 100]");
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", ""}),
            "--episodes '': expected an integer >= 1");
}

TEST(CommandLine, RefusesNumbersOutsideTheirRangeOrType) {
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", "0"}),
            "--episodes '0': expected an integer >= 1");
  EXPECT_EQ(errorOf({"--config", "a", "--percent", "100.5"}),
            "--percent '100.5': expected a number in [0, 100]");
  // strtoull alone would wrap these to huge seeds.
  EXPECT_EQ(errorOf({"--config", "a", "--seed", "-1"}), "--seed '-1': expected an integer");
  EXPECT_EQ(errorOf({"--config", "a", "--episodes", "99999999999"}),
            "--episodes '99999999999': expected an integer >= 1");
}

TEST(CommandLine, RefusesUnknownRepeatedMissingAndForgottenOptions) {
  EXPECT_EQ(errorOf({"--config", "a", "--episode", "5"}), "unknown option '--episode'");
  EXPECT_EQ(errorOf({"--config", "a", "--config", "b"}), "--config given more than once");
  EXPECT_EQ(errorOf({"--episodes", "5"}), "--config is required");
  EXPECT_EQ(errorOf({"--config", "a", "--episodes"}), "--episodes needs a value");
  EXPECT_EQ(errorOf({"--config", "--episodes", "5"}),
            "--config needs a value (got option '--episodes')");
  EXPECT_EQ(errorOf({"a.yaml"}), "unknown option 'a.yaml'");
}

TEST(CommandLine, HelpStopsBeforeAnyCheckAndExitsZero) {
  EvalOptions o;
  CommandLine cli = evalLine(&o);
  EXPECT_FALSE(parse(cli, {"--help"}));  // --config is required, but not for --help
  const char* help[] = {"tool", "-h"};
  EXPECT_EQ(evalLine(&o).parseOrExitStatus(2, help), 0);
  const char* bad[] = {"tool", "--config", "a", "--seed", "x"};
  EXPECT_EQ(evalLine(&o).parseOrExitStatus(5, bad), 2);
  const char* good[] = {"tool", "--config", "a"};
  EXPECT_EQ(evalLine(&o).parseOrExitStatus(3, good), std::nullopt);
}

TEST(CommandLine, EachHandsEveryValueInOrderToItsParserWhoseErrorIsAUsageError) {
  // hps_eval --skill-duration box=500 --skill-duration goal=250: a structured value per use.
  std::vector<std::pair<std::string, int>> parsed;
  auto line = [&parsed] {
    CommandLine cli("tool", "usage: tool [--pair NAME=N ...]");
    cli.each("--pair", [&parsed](const std::string& v) {
      const auto eq = v.find('=');
      if (eq == std::string::npos) throw UsageError("--pair '" + v + "': expected NAME=N");
      parsed.emplace_back(v.substr(0, eq), parseNumber<int>("--pair", v.substr(eq + 1), 1, 9));
    });
    return cli;
  };
  CommandLine cli = line();
  ASSERT_TRUE(parse(cli, {"--pair", "a=1", "--pair", "b=2"}));
  EXPECT_EQ(parsed, (std::vector<std::pair<std::string, int>>{{"a", 1}, {"b", 2}}));
  CommandLine bad = line();
  try {
    parse(bad, {"--pair", "c"});
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--pair 'c': expected NAME=N");
  }
  const char* out_of_range[] = {"tool", "--pair", "d=10"};
  EXPECT_EQ(line().parseOrExitStatus(3, out_of_range), 2);
}

}  // namespace
}  // namespace mlps_sim
