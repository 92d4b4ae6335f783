// common/cli.h: the validators every program's numbers go through, $EVTOL_DDS_DOMAIN, and
// the policy (help and version answered, a bad command line exit 2 naming what is wrong) on
// a CLI::App configured as the programs' are. (Each program's own command line:
// tests/integration/program_flags_test.sh.)

#include "common/cli.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace evtol::cli {
namespace {

// What `v` says of `text`: its error ("" when accepted), and the text it hands on.
struct Checked {
  std::string error, text;
};
Checked check(const CLI::Validator& v, std::string text) {
  const std::string error = v(text);
  return {error, text};
}

TEST(Cli, NumbersAreWhollyDecimalNumbers) {
  const CLI::Validator any = number();
  for (const char* ok : {"1.5", "-2", "+3", "1e3", ".5", "0"}) EXPECT_EQ(check(any, ok).error, "") << ok;
  for (const char* bad : {"12abc", "", " 5", "5 ", "0x10", "inf", "nan", "1.5.2", "--5", "+-5", "1e999"}) {
    EXPECT_EQ(check(any, bad).error, "expected a number, got '" + std::string(bad) + "'") << bad;
  }
}

TEST(Cli, NumbersOutOfTheirRangeSayTheRange) {
  EXPECT_EQ(check(non_negative(), "-1").error, "expected a number >= 0, got '-1'");
  EXPECT_EQ(check(non_negative(), "0").error, "");
  EXPECT_EQ(check(positive(), "0").error, "expected a number > 0, got '0'");
  EXPECT_EQ(check(number(0.001, 1e7), "2e7").error, "expected a number 0.001..1e+07, got '2e7'");
  EXPECT_EQ(check(number(0.0, 120.0, true), "0").error, "expected a number > 0 and <= 120, got '0'");
  EXPECT_EQ(check(non_negative(), "-1x").error, "expected a number, got '-1x' (a number >= 0)");
}

TEST(Cli, ANumberReachesItsOptionExactlyAsRead) {
  // CLI11 converts with strtold and a cast, which may round a decimal twice; the validator
  // hands it a text that converts exactly. The long one is 1 + 2^-53 (halfway between two
  // doubles) + 1e-21: strtod rounds it up, strtold to the halfway point and the cast then to
  // even, 1.0.
  for (const char* text : {"0.1", "-2.5e-7", "0.30000000000000004", "1e300", "-0", "1.000000000000000111022302462515655"}) {
    CLI::App app("test", "t");
    double v = 0.0;
    app.add_option("--x", v)->transform(number());
    const char* argv[] = {"t", "--x", text};
    app.parse(3, argv);
    EXPECT_EQ(v, std::strtod(text, nullptr)) << text;
    EXPECT_EQ(std::signbit(v), text[0] == '-') << text;
  }
}

TEST(Cli, IntegersAreDecimalAndFitTheirOption) {
  CLI::App app("test", "t");
  int i = 0;
  std::uint32_t u = 0;
  app.add_option("--i", i)->transform(integer(0, 1000));
  app.add_option("--u", u)->transform(integer<std::uint32_t>());
  const char* argv[] = {"t", "--i", "010", "--u", "4294967295"};
  app.parse(5, argv);
  EXPECT_EQ(i, 10) << "decimal, not CLI11's octal";
  EXPECT_EQ(u, 4294967295u);

  const CLI::Validator vehicle = integer<std::uint32_t>();
  EXPECT_EQ(check(vehicle, "-1").error, "expected an integer >= 0, got '-1'");
  EXPECT_EQ(check(vehicle, "4294967296").error, "expected an integer 0..4294967295, got '4294967296'");
  EXPECT_EQ(check(vehicle, "1.5").error, "expected an integer >= 0, got '1.5'");
  EXPECT_EQ(check(vehicle, "12abc").error, "expected a number, got '12abc' (an integer >= 0)");
  EXPECT_EQ(check(vehicle, "+7").text, "7");
  EXPECT_EQ(check(integer(1), "0").error, "expected an integer >= 1, got '0'");
  EXPECT_EQ(check(integer(), "99999999999").error, "expected an integer -2147483648..2147483647, got '99999999999'");
}

TEST(Cli, DdsDomainsAre0To232) {
  EXPECT_EQ(check(dds_domain(), "0").error, "");
  EXPECT_EQ(check(dds_domain(), "232").error, "");
  EXPECT_EQ(check(dds_domain(), "233").error, "expected an integer 0..232, got '233'");
  EXPECT_EQ(check(dds_domain(), "300").error, "expected an integer 0..232, got '300'");
  EXPECT_EQ(check(dds_domain(), "-1").error, "expected an integer 0..232, got '-1'");
  EXPECT_EQ(check(dds_domain(), "12abc").error, "expected a number, got '12abc' (an integer 0..232)");
}

TEST(Cli, TheDomainVariableIsCheckedLikeTheOption) {
  int domain = 5;
  ::unsetenv("EVTOL_DDS_DOMAIN");
  EXPECT_EQ(domain_from_environment(domain), "");
  EXPECT_EQ(domain, 5);
  ::setenv("EVTOL_DDS_DOMAIN", "", 1);
  EXPECT_EQ(domain_from_environment(domain), "");
  EXPECT_EQ(domain, 5);
  ::setenv("EVTOL_DDS_DOMAIN", "17", 1);
  EXPECT_EQ(domain_from_environment(domain), "");
  EXPECT_EQ(domain, 17);
  for (const char* bad : {"12abc", "300", "-1"}) {
    ::setenv("EVTOL_DDS_DOMAIN", bad, 1);
    const std::string e = domain_from_environment(domain);
    EXPECT_EQ(e.rfind("$EVTOL_DDS_DOMAIN (the default of --domain): expected ", 0), 0u) << e;
    EXPECT_NE(e.find(std::string("got '") + bad + "'"), std::string::npos) << e;
    EXPECT_EQ(domain, 17);
  }
  ::unsetenv("EVTOL_DDS_DOMAIN");
}

TEST(Cli, ChoicesNameTheirValues) {
  EXPECT_EQ(check(one_of({"on", "off"}), "maybe").error, "expected on or off, got 'maybe'");
  EXPECT_EQ(check(one_of({"a", "b", "c"}), "d").error, "expected a, b or c, got 'd'");
  EXPECT_EQ(check(one_of({"on", "off"}), "off").error, "");
}

// A program as the projects' are, with its outputs.
struct Program {
  CLI::App app{"Does a test thing.", "prog"};
  std::string file, mode = "a";
  double wall_s = 0.0;
  int count = 1;
  bool flag = false;
  std::ostringstream out, err;

  Program() {
    configure(app, [] { return std::string("prog 9.9.9"); }, "Exit codes: 0 ok, 2 bad command line.");
    app.add_option("--file", file, "the input")->required()->type_name("FILE");
    app.add_option("--mode", mode, "a or b")->check(one_of({"a", "b"}))->type_name("a|b");
    app.add_option("--wall-s", wall_s, "seconds")->transform(non_negative())->type_name("S");
    app.add_option("--count", count, "how many")->transform(integer(1))->type_name("N");
    app.add_flag("--flag", flag, "a flag");
  }
  std::optional<int> parse(std::vector<const char*> args) {
    args.insert(args.begin(), "prog");
    return parse_command_line(app, static_cast<int>(args.size()), args.data(), out, err);
  }
};

TEST(Cli, HelpAndVersionExitZeroOnStdout) {
  Program p;
  EXPECT_EQ(p.parse({"--help"}), 0);
  const std::string help = p.out.str();
  EXPECT_EQ(help.rfind("usage: prog --file FILE [--mode a|b] [--wall-s S] [--count N] [--flag]\n"
                       "       prog --help | --version\n",
                       0),
            0u)
      << help;
  EXPECT_NE(help.find("Does a test thing."), std::string::npos);
  EXPECT_NE(help.find("--wall-s S"), std::string::npos);
  EXPECT_NE(help.find("Exit codes: 0 ok, 2 bad command line."), std::string::npos);
  EXPECT_EQ(p.err.str(), "");

  Program v;
  EXPECT_EQ(v.parse({"--file", "x", "--version"}), 0);
  EXPECT_EQ(v.out.str(), "prog 9.9.9\n");
  Program h;
  EXPECT_EQ(h.parse({"-h"}), 0);
  EXPECT_EQ(h.out.str(), help);
}

TEST(Cli, HelpAndVersionWinOverAnErrorBesideThem) {
  Program p;
  EXPECT_EQ(p.parse({"--count", "x", "--help"}), 0);
  EXPECT_EQ(p.out.str().rfind("usage: prog", 0), 0u);
  Program v;
  EXPECT_EQ(v.parse({"--no-such", "--version"}), 0);
  EXPECT_EQ(v.out.str(), "prog 9.9.9\n");
  Program m;
  EXPECT_EQ(m.parse({"--version", "--wall-s"}), 0);  // a missing value too
  EXPECT_EQ(m.out.str(), "prog 9.9.9\n");
}

TEST(Cli, ABadCommandLineExitsTwoNamingWhatIsWrong) {
  const struct {
    std::vector<const char*> args;
    std::string error;
  } cases[] = {
      {{"--file", "x", "--wall-s", "-1"}, "prog: --wall-s: expected a number >= 0, got '-1'"},
      {{"--file", "x", "--count", "12abc"}, "prog: --count: expected a number, got '12abc' (an integer >= 1)"},
      {{"--file", "x", "--mode", "c"}, "prog: --mode: expected a or b, got 'c'"},
      {{"--file", "x", "--count"}, "prog: --count needs a value"},
      {{"--file", "x", "--bogus"}, "prog: unknown argument '--bogus'"},
      {{"--bogus"}, "prog: unknown argument '--bogus'"},  // before the missing --file
      {{"--file", "x", "stray", "words"}, "prog: unknown arguments 'stray', 'words'"},
      {{}, "prog: --file is required"},
  };
  for (const auto& c : cases) {
    Program p;
    EXPECT_EQ(p.parse(c.args), kBadCommandLine) << c.error;
    const std::string err = p.err.str();
    EXPECT_EQ(err.rfind(c.error + "\nusage: prog --file FILE", 0), 0u) << err;
    EXPECT_NE(err.find("Try 'prog --help' for more information.\n"), std::string::npos) << err;
    EXPECT_EQ(p.out.str(), "");
  }
}

TEST(Cli, AnOptionMayRepeatTheLastValueCounts) {
  Program p;
  EXPECT_EQ(p.parse({"--file", "a", "--count", "2", "--file", "b", "--count", "3", "--flag", "--flag"}), std::nullopt);
  EXPECT_EQ(p.file, "b");
  EXPECT_EQ(p.count, 3);
  EXPECT_TRUE(p.flag);
  Program q;
  EXPECT_EQ(q.parse({"--file", "-", "--wall-s", "-0.5"}), kBadCommandLine) << "a negative number is a value";
  EXPECT_NE(q.err.str().find("--wall-s: expected a number >= 0, got '-0.5'"), std::string::npos) << q.err.str();
}

TEST(Cli, TheSynopsisWrapsUnderItsFirstOption) {
  CLI::App app("", "a_rather_long_program_name");
  configure(app, [] { return std::string("v"); });
  std::string s;
  for (int i = 0; i < 12; ++i) app.add_option("--option-number-" + std::to_string(i), s)->type_name("VALUE");
  const std::string text = synopsis(app, app.get_name());
  std::istringstream lines(text);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    EXPECT_LE(line.size(), kHelpWidth) << line;
    if (n > 0 && line.find("--help") == std::string::npos) {
      EXPECT_EQ(line.rfind(std::string(34, ' ') + "[--option", 0), 0u) << line;
    }
  }
  EXPECT_GT(n, 3);
}

// A positional argument stands in the synopsis as its type name; a bad command line of a
// program with one said so instead of crashing (evtol_campaign run FILE).
TEST(Cli, APositionalArgumentIsItsTypeNameInTheSynopsis) {
  CLI::App app("", "prog");
  configure(app, [] { return std::string("v"); });
  std::string file, out;
  CLI::App* run = app.add_subcommand("run", "run a file");
  run->add_option("file", file, "the file")->required()->type_name("FILE");
  run->add_option("--out", out, "where")->type_name("DIR");
  EXPECT_EQ(synopsis(*run, "prog run").rfind("usage: prog run FILE [--out DIR]", 0), 0u) << synopsis(*run, "prog run");
}

}  // namespace
}  // namespace evtol::cli
