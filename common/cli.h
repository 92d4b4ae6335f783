#pragma once
// Every program's command line, in one style (CLI11 2.1.2, Debian's libcli11-dev):
//   --help, -h   the usage on stdout, exit 0: the synopsis, what the program does, each
//                option with its unit and default, and a footer (exit codes, formats)
//   --version    evtol::program::version_line(program) on stdout, exit 0
//   Both are answered wherever they stand, also on a command line that is otherwise wrong.
//   A bad command line (an unknown option, a missing value, a number that is not wholly a
//   number or is out of range, a bad $EVTOL_DDS_DOMAIN): "<program>: <what is wrong>", the
//   synopsis and a pointer to --help on stderr, exit kBadCommandLine (2).
//   Any option may be given more than once: the last value counts.
// Numbers go through the validators below, given with ->transform(): CLI11's own reading
// takes integers with strtoll in base 0 ("010" is 8, "0x10" is 16) and floating point with
// strtold, which takes "inf", "0x1p3" and leading spaces and may round a decimal twice. The
// validators read the text with std::from_chars and hand CLI11 a text its conversion reads
// as exactly that number (->check() would keep the text as typed).
//
// A program: cli::App app(name, description, footer);
// app.add_option("--wall-s", o.wall_s, "...")->transform(cli::non_negative())->type_name("S");
// app.parse_or_exit(argc, argv); checks across options after that call app.fail(what).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/program_info.h"

namespace evtol::cli {

inline constexpr int kBadCommandLine = 2;

// The largest DDS domain id: the RTPS default port mapping (RTPS 2.2, 9.6.1.1: port base
// 7400 + 250 per domain, plus the participant offsets) leaves the UDP port range after 232.
inline constexpr int kDdsDomainMax = 232;

// Help text width in columns, and the column option descriptions start at.
inline constexpr std::size_t kHelpWidth = 100;
inline constexpr std::size_t kOptionColumn = 32;

namespace detail {

inline std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// `text` without one leading '+' ("+5" is a number; "+-5" is not).
inline std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

// `v` as a hexadecimal floating-point literal: CLI11 converts an option's text with
// strtold and then casts to double, which can round a decimal text twice; this text
// converts back to exactly `v`.
inline std::string exact_text(double v) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::abs(v), std::chars_format::hex);
  return (std::signbit(v) ? "-0x" : "0x") + std::string(buf, r.ptr);
}

inline std::string got(const std::string& text) { return ", got '" + text + "'"; }

inline std::string not_a_number(const std::string& text, const std::string& expected) {
  return "expected a number" + got(text) + (expected.empty() ? "" : " (" + expected + ")");
}

// "a", "a or b", "a, b or c".
inline std::string or_list(const std::vector<std::string>& words) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) s += i + 1 == words.size() ? " or " : ", ";
    s += words[i];
  }
  return s;
}

// Each line of `text` wrapped at `width` columns, continued under the line's own leading
// spaces plus `indent`; the first line starts at column `column` (what precedes it is the
// caller's).
inline std::string fill(const std::string& text, std::size_t indent, std::size_t column, std::size_t width) {
  std::string out;
  std::istringstream lines(text);
  bool first_line = true;
  for (std::string line; std::getline(lines, line);) {
    const std::size_t lead = std::min(line.find_first_not_of(' '), line.size());
    const std::string margin(indent + lead, ' ');
    const bool blank = lead == line.size();
    std::string current = blank ? std::string() : first_line ? std::string(lead, ' ') : margin;
    std::size_t col = first_line ? column : 0;
    if (!first_line) out += '\n';
    first_line = false;
    bool empty = true;
    std::istringstream words(line.substr(lead));
    for (std::string w; words >> w;) {
      if (!empty && col + current.size() + 1 + w.size() > width) {
        out += current + '\n';
        current = margin + w;
        col = 0;
      } else {
        current += (empty ? "" : " ") + w;
      }
      empty = false;
    }
    out += current;
  }
  return out;
}

// `prefix` and the `items` after it, wrapped at kHelpWidth under the first item.
inline std::string wrap_items(const std::string& prefix, const std::vector<std::string>& items) {
  if (items.empty()) return prefix + '\n';
  std::string out, line = prefix + ' ' + items.front();
  const std::string indent(prefix.size() + 1, ' ');
  for (std::size_t i = 1; i < items.size(); ++i) {
    if (line.size() + 1 + items[i].size() > kHelpWidth) {
      out += line + '\n';
      line = indent + items[i];
    } else {
      line += ' ' + items[i];
    }
  }
  return out + line + '\n';
}

// `app`'s options as a synopsis: the required ones ("--name TYPE") first, then the others
// in brackets ("[--name TYPE]", a flag "[--name]"), each in the order they were added.
inline std::vector<std::string> option_items(const CLI::App& app) {
  std::vector<std::string> required, optional;
  for (const CLI::Option* o : app.get_options()) {
    if (o == app.get_help_ptr() || o == app.get_help_all_ptr() || o == app.get_version_ptr()) continue;
    std::string item;
    if (o->get_lnames().empty() && o->get_snames().empty()) {  // a positional: its type name (FILE)
      item = o->get_type_name().empty() ? o->get_name() : o->get_type_name();
    } else {
      item = o->get_lnames().empty() ? "-" + o->get_snames().front() : "--" + o->get_lnames().front();
      if (o->get_type_size() != 0 && !o->get_type_name().empty()) item += " " + o->get_type_name();
    }
    if (o->get_required()) required.push_back(item);
    else optional.push_back("[" + item + "]");
  }
  required.insert(required.end(), optional.begin(), optional.end());
  return required;
}

// The command as typed: the program and the subcommands down to `app`.
inline std::string full_name(const CLI::App& app) {
  std::string name = app.get_name();
  for (const CLI::App* p = app.get_parent(); p != nullptr; p = p->get_parent()) name = p->get_name() + " " + name;
  return name;
}

// The subcommand the command line selected (the deepest), or `root`.
inline const CLI::App& selected(const CLI::App& root) {
  const CLI::App* app = &root;
  while (!app->get_subcommands().empty()) app = app->get_subcommands().front();
  return *app;
}

}  // namespace detail

// The finite number `text` wholly is, in decimal (std::from_chars: digits, a point, an
// exponent, a sign; not hex, inf or nan, no spaces or anything after it), or nothing. For
// parts of an option's value (A:B:N); a whole value takes a validator below.
inline std::optional<double> whole_number(std::string_view text) {
  text = detail::without_plus(text);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// --- Validators (CLI::Option::transform for the numbers, check for one_of) ---

// Wholly a number (whole_number()) within [lo, hi] (above lo, not at it, with `above_lo`).
inline CLI::Validator number(double lo = -std::numeric_limits<double>::infinity(),
                             double hi = std::numeric_limits<double>::infinity(), bool above_lo = false) {
  std::string expected;
  const std::string from = std::string(above_lo ? "> " : ">= ") + detail::shortest(lo);
  if (std::isfinite(lo) && std::isfinite(hi)) {
    expected = above_lo ? "a number " + from + " and <= " + detail::shortest(hi)
                        : "a number " + detail::shortest(lo) + ".." + detail::shortest(hi);
  } else if (std::isfinite(lo)) expected = "a number " + from;
  else if (std::isfinite(hi)) expected = "a number <= " + detail::shortest(hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> v = whole_number(text);
        if (!v) return detail::not_a_number(text, expected);
        if (*v < lo || *v > hi || (above_lo && *v == lo)) return "expected " + expected + detail::got(text);
        text = detail::exact_text(*v);
        return "";
      },
      "");
}

// A number >= 0: durations, rates, times.
inline CLI::Validator non_negative() { return number(0.0); }

// A number > 0.
inline CLI::Validator positive() { return number(0.0, std::numeric_limits<double>::infinity(), true); }

// Wholly a decimal integer within [lo, hi] (and the option's type `Int`).
template <class Int = int>
CLI::Validator integer(Int lo = std::numeric_limits<Int>::min(), Int hi = std::numeric_limits<Int>::max()) {
  static_assert(std::is_integral_v<Int> && sizeof(Int) <= sizeof(long long));
  const auto expectation = [lo, hi](bool full) {
    const bool has_lo = lo != std::numeric_limits<Int>::min() || std::is_unsigned_v<Int>;  // ">= 0" says it
    const bool has_hi = hi != std::numeric_limits<Int>::max();
    if (full || (has_lo && has_hi)) return "an integer " + std::to_string(lo) + ".." + std::to_string(hi);
    if (has_lo) return "an integer >= " + std::to_string(lo);
    if (has_hi) return "an integer <= " + std::to_string(hi);
    return std::string("an integer");
  };
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        const std::optional<double> d = whole_number(text);
        if (!d) return detail::not_a_number(text, expectation(false));
        const std::string_view t = detail::without_plus(text);
        Int v{};
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        const bool whole = end == t.data() + t.size();
        if (whole && ec == std::errc() && v >= lo && v <= hi) {
          text = std::to_string(v);  // plain decimal: CLI11 reads "010" as octal
          return "";
        }
        // Outside the range, also where Int cannot hold it ("-1" for an unsigned option).
        const bool below = *d < static_cast<double>(lo), above = *d > static_cast<double>(hi);
        if ((whole && ec == std::errc()) || below || above) {
          return "expected " + expectation(above && hi == std::numeric_limits<Int>::max()) + detail::got(text);
        }
        return "expected " + expectation(false) + detail::got(text);  // "1.5", "1e3"
      },
      "");
}

// A DDS domain id, 0..kDdsDomainMax.
inline CLI::Validator dds_domain() { return integer<int>(0, kDdsDomainMax); }

// One of `choices`, spelt exactly.
inline CLI::Validator one_of(std::vector<std::string> choices) {
  return CLI::Validator(
      [choices](std::string& text) -> std::string {
        if (std::find(choices.begin(), choices.end(), text) != choices.end()) return "";
        return "expected " + detail::or_list(choices) + detail::got(text);
      },
      "");
}

// $EVTOL_DDS_DOMAIN, the default of --domain, into `domain` when it is set and not empty;
// the error naming the variable when it is not a DDS domain (and `domain` left as it was).
inline std::string domain_from_environment(int& domain) {
  const char* env = std::getenv("EVTOL_DDS_DOMAIN");
  if (env == nullptr || *env == '\0') return "";
  std::string text = env;
  if (const std::string e = dds_domain()(text); !e.empty()) return "$EVTOL_DDS_DOMAIN (the default of --domain): " + e;
  domain = std::stoi(text);
  return "";
}

// --- Help ---

// The synopsis of `app` (called `name`): one "usage:" line per command, the options of each.
inline std::string synopsis(const CLI::App& app, const std::string& name) {
  std::string out;
  const auto line = [&](const std::string& command, const std::vector<std::string>& items) {
    out += detail::wrap_items((out.empty() ? "usage: " : "       ") + command, items);
  };
  const std::vector<std::string> own = detail::option_items(app);
  const auto subcommands = app.get_subcommands([](const CLI::App* s) { return !s->get_name().empty(); });
  if (subcommands.empty() || !own.empty()) line(name, own);
  for (const CLI::App* s : subcommands) line(name + " " + s->get_name(), detail::option_items(*s));
  if (app.get_parent() == nullptr) line(name, {"--help", "|", "--version"});
  return out;
}

// CLI11's help with the synopsis first, the description after it, and the descriptions of
// options and the footer wrapped at kHelpWidth.
class Formatter : public CLI::Formatter {
 public:
  Formatter() { column_width(kOptionColumn); }

  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::string out = synopsis(*app, name);
    if (!app->get_description().empty()) out += '\n' + detail::fill(app->get_description(), 0, 0, kHelpWidth) + '\n';
    out += make_positionals(app) + make_groups(app, mode) + make_subcommands(app, mode);
    if (!app->get_footer().empty()) out += '\n' + detail::fill(app->get_footer(), 0, 0, kHelpWidth) + '\n';
    return out;
  }

  std::string make_usage(const CLI::App* app, std::string name) const override { return synopsis(*app, name); }

  std::string make_subcommand(const CLI::App* sub) const override { return entry("  " + sub->get_name(), sub->get_description()); }

  std::string make_option(const CLI::Option* opt, bool is_positional) const override {
    return entry("  " + make_option_name(opt, is_positional) + make_option_opts(opt), make_option_desc(opt));
  }

 private:
  // `head`, then `desc` from the description column on, wrapped.
  std::string entry(std::string head, const std::string& desc) const {
    if (desc.empty()) return head + '\n';
    if (head.size() >= column_width_) head += '\n' + std::string(column_width_, ' ');
    else head += std::string(column_width_ - head.size(), ' ');
    return head + detail::fill(desc, column_width_, column_width_, kHelpWidth) + '\n';
  }
};

// --- The policy ---

// The project's style on `app` (see the top of this file); `version_line` answers --version.
inline void configure(CLI::App& app, std::function<std::string()> version_line, std::string footer = "") {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.set_help_flag("-h,--help", "print this help and exit");
  app.set_version_flag("--version", std::move(version_line), "print the version and exit");
  app.formatter(std::make_shared<Formatter>());
  app.footer(std::move(footer));
}

// What a bad command line prints: "<program>: <what>", the synopsis of the command it
// selected, and where to read more.
inline std::string error_text(const CLI::App& root, const std::string& what) {
  const CLI::App& app = detail::selected(root);
  const std::string name = detail::full_name(app);
  return root.get_name() + ": " + what + "\n" + synopsis(app, name) + "Try '" + name +
         " --help' for more information.\n";
}

// Parses `argv` into `app`'s options. Nothing when the program is to run; else the status
// to exit with: 0 after --help or --version (their text on `out`), kBadCommandLine after a
// bad command line (error_text() on `err`).
inline std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv, std::ostream& out,
                                             std::ostream& err) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << '\n';
    return 0;
  } catch (const CLI::ParseError& e) {
    for (int i = 1; i < argc; ++i) {  // answered wherever they stand, even beside an error
      const std::string_view a = argv[i];
      if (a == "--help" || a == "-h") {
        out << app.help();
        return 0;
      }
      if (a == "--version") {
        out << app.version() << '\n';
        return 0;
      }
    }
    std::string what = e.what();
    // An argument no option takes: said first (CLI11 checks required options before it
    // looks at what is left over, and a stray word may have shifted what follows it).
    if (const std::vector<std::string> extra = app.remaining(true); !extra.empty()) {
      what = extra.size() == 1 ? "unknown argument '" + extra.front() + "'"
                               : "unknown arguments '" + CLI::detail::join(extra, "', '") + "'";
    } else if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr && argc > 1) {
      // An option that ends the command line without its value: CLI11 says "1 required
      // TYPE missing"; say it plainly.
      const std::string last = argv[argc - 1];
      const CLI::Option* o = detail::selected(app).get_option_no_throw(last);
      if (o == nullptr) o = app.get_option_no_throw(last);
      if (o != nullptr && o->get_type_size_min() > 0) what = last + " needs a value";
    }
    err << error_text(app, what);
    return kBadCommandLine;
  }
}

// A program's command line: configure()d with its version line, and parsed by
// parse_or_exit(), which exits on --help, --version or a bad command line.
class App : public CLI::App {
 public:
  App(const std::string& program, std::string description, std::string footer = "")
      : CLI::App(std::move(description), program) {
    configure(*this, [program] { return evtol::program::version_line(program); }, std::move(footer));
  }

  // --domain N (0..kDdsDomainMax); without it $EVTOL_DDS_DOMAIN, read after parsing and
  // checked the same way (domain_from_environment); without both `domain` stays as it is.
  CLI::Option* add_dds_domain(int& domain) {
    CLI::Option* opt = add_option("--domain", domain, "DDS domain, 0-" + std::to_string(kDdsDomainMax) +
                                                          " (default: $EVTOL_DDS_DOMAIN, else " +
                                                          std::to_string(domain) + ")");
    opt->transform(dds_domain())->type_name("N");
    after_parse_.push_back([opt, &domain] { return opt->count() > 0 ? std::string() : domain_from_environment(domain); });
    return opt;
  }

  // --log-level LEVEL: spdlog's level, set as it is read (evtol::program::set_log_level,
  // whose error for a name it does not know is a bad command line).
  // --turbulence LEVEL and --turbulence-seed N: the run option of sim/scenario.h's
  // set_turbulence (level empty when not given: the scenario's own).
  void add_turbulence(std::string& level, std::uint64_t& seed) {
    add_option("--turbulence", level,
               "MIL-F-8785C Dryden turbulence of this level over the flight, instead of the scenario's (default: "
               "the scenario's turbulence block, if any)")
        ->check(one_of({"light", "moderate", "severe"}))
        ->type_name("light|moderate|severe");
    add_option("--turbulence-seed", seed, "the turbulence's seed, 0-2^31 (default " + std::to_string(seed) + ")")
        ->transform(integer<std::uint64_t>(0, 2147483647))
        ->type_name("N");
  }

  CLI::Option* add_log_level() {
    return add_option_function<std::string>(
               "--log-level",
               [](const std::string& name) {
                 if (const std::string e = evtol::program::set_log_level(name); !e.empty()) throw CLI::ValidationError(e);
               },
               "log level: trace, debug, info, warn, error, critical or off (default info)")
        ->type_name("LEVEL");
  }

  // Parses; exits 0 after --help or --version and kBadCommandLine after a bad command line.
  void parse_or_exit(int argc, char** argv) {
    if (const std::optional<int> status = parse_command_line(*this, argc, argv, std::cout, std::cerr)) {
      std::cout.flush();
      std::exit(*status);
    }
    for (const auto& check : after_parse_) {
      if (const std::string e = check(); !e.empty()) fail(e);
    }
  }

  // A command line wrong in a way no single option says (a combination, a missing one):
  // error_text() on stderr, exit kBadCommandLine.
  [[noreturn]] void fail(const std::string& what) const {
    std::cerr << error_text(*this, what);
    std::exit(kBadCommandLine);
  }

 private:
  std::vector<std::function<std::string()>> after_parse_;  // each: an error, or ""
};

}  // namespace evtol::cli
