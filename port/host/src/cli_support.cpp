#include "cli_support.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "mpso_host/visible_text.hpp"

namespace mpso_host::cli {

std::string in_quotes(const std::string& s) { return "\"" + visible(s) + "\""; }

void print_error(const char* tool, const std::string& message) {
  const std::string line = std::string(tool) + ": " + visible(message) + "\n";
  (void)std::fputs(line.c_str(), stderr);  // nothing better to do if stderr fails
}

std::string version_line(const char* tool) { return std::string(tool) + " " + kVersion; }

namespace {

// Whole string a decimal integer in [lo, hi]: "12x", "", "-", "010x", "1e3" and "0x10" are refused.
bool parse_integer(const std::string& s, long long lo, long long hi, long long& out) {
  if (s.empty() || s.size() > 20) return false;
  const std::size_t i = (s[0] == '-' || s[0] == '+') ? 1U : 0U;
  if (i == s.size()) return false;
  for (std::size_t k = i; k < s.size(); ++k) {
    if (s[k] < '0' || s[k] > '9') return false;
  }
  errno = 0;
  const long long v = std::strtoll(s.c_str(), nullptr, 10);
  if (errno != 0 || v < lo || v > hi) return false;
  out = v;
  return true;
}

// Whole string one finite decimal number ("0.5", "-2", "1e3"); strtod alone
// would also take "nan", "inf", hex floats and leading blanks.
bool parse_real(const std::string& s, double& out) {
  if (s.empty() || s.size() > 64 || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  if (s.find_first_of("0123456789") == std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

}  // namespace

bool parse_reals(const std::string& s, int n, double* out) {
  std::size_t begin = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t comma = s.find(',', begin);
    const bool last = i == n - 1;
    if (last != (comma == std::string::npos)) return false;
    const std::string part = s.substr(begin, last ? std::string::npos : comma - begin);
    if (!parse_real(part, out[i])) return false;
    begin = comma + 1;
  }
  return true;
}

namespace {

std::string range_text(long long lo, long long hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

}  // namespace

std::string number_text(double v) {
  char buf[32];
  (void)std::snprintf(buf, sizeof buf, "%g", v);  // 32 bytes hold any %g
  return buf;
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) {
    if (!s.empty()) s += ", ";
    s += w;
  }
  return s;
}

namespace {

// The first comma-separated part of `text` that `ok` refuses, into `bad`;
// false when every part is good.
template <class Ok>
bool find_bad_part(const std::string& text, const Ok& ok, std::string& bad) {
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    std::string part = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    if (!ok(part)) {
      bad = std::move(part);
      return true;
    }
    if (comma == std::string::npos) return false;
    begin = comma + 1;
  }
}

// A validator of `check` (which returns "" or what is wrong with the text,
// and may rewrite it), with no description or name for the help.
CLI::Validator checking(std::function<std::string(std::string&)> check) {
  return CLI::Validator(std::move(check), "", "");
}

}  // namespace

CLI::Validator Integer(long long lo, long long hi) {
  return checking([lo, hi](std::string& text) {
    long long v = 0;
    if (!parse_integer(text, lo, hi, v)) return in_quotes(text) + " is not an integer in " + range_text(lo, hi);
    text = std::to_string(v);
    return std::string();
  });
}

CLI::Validator Real(double lo, double hi, const std::string& unit) {
  return checking([lo, hi, unit](std::string& text) {
    double v = 0.0;
    if (!parse_real(text, v)) return in_quotes(text) + " is not a number" + (unit.empty() ? "" : " of " + unit);
    if (!(v >= lo && v <= hi)) {
      return in_quotes(text) + " is outside [" + number_text(lo) + ", " + number_text(hi) + "]" +
             (unit.empty() ? "" : " " + unit);
    }
    char buf[48];
    (void)std::snprintf(buf, sizeof buf, "%a", v);  // 48 bytes hold any double's %a
    text = buf;
    return std::string();
  });
}

CLI::Validator Reals(int n, const std::string& what) {
  return checking([n, what](const std::string& text) {
    std::vector<double> v(static_cast<std::size_t>(n));
    if (!parse_reals(text, n, v.data())) return in_quotes(text) + " is not " + what;
    return std::string();
  });
}

CLI::Validator IntegerList(long long lo, long long hi) {
  return checking([lo, hi](const std::string& text) {
    std::string bad;
    long long v = 0;
    if (!find_bad_part(
            text, [&](const std::string& part) { return parse_integer(part, lo, hi, v); }, bad)) {
      return std::string();
    }
    return in_quotes(bad) + " is not an integer in " + range_text(lo, hi) + " (a list: 25,64,128)";
  });
}

CLI::Validator RealList(double lo, double hi, const std::string& unit) {
  return checking([lo, hi, unit](const std::string& text) {
    std::string bad;
    const auto ok = [lo, hi](const std::string& part) {
      double v = 0.0;
      return parse_real(part, v) && v >= lo && v <= hi;
    };
    if (!find_bad_part(text, ok, bad)) return std::string();
    return in_quotes(bad) + " is not a number of " + unit + " in [" + number_text(lo) + ", " + number_text(hi) +
           "] (a list: 1,10,100)";
  });
}

std::vector<long long> integer_list(const std::string& text) {
  std::vector<long long> v;
  std::string unused;
  (void)find_bad_part(
      text,
      [&v](const std::string& part) {
        long long x = 0;
        (void)parse_integer(part, -(1LL << 62), 1LL << 62, x);
        v.push_back(x);
        return true;
      },
      unused);
  return v;
}

std::vector<double> real_list(const std::string& text) {
  std::vector<double> v;
  std::string unused;
  (void)find_bad_part(
      text,
      [&v](const std::string& part) {
        double x = 0.0;
        (void)parse_real(part, x);
        v.push_back(x);
        return true;
      },
      unused);
  return v;
}

CLI::Validator OneOf(std::vector<std::string> words, const std::string& what) {
  return checking([words = std::move(words), what](const std::string& text) {
    if (std::find(words.begin(), words.end(), text) != words.end()) return std::string();
    return "unknown " + what + " " + in_quotes(text) + " (" + join(words) + ")";
  });
}

CLI::Validator WordList(std::vector<std::string> words) {
  return checking([words = std::move(words)](const std::string& text) {
    std::string bad;
    const auto known = [&words](const std::string& part) {
      return std::find(words.begin(), words.end(), part) != words.end();
    };
    if (!find_bad_part(text, known, bad)) return std::string();
    return in_quotes(bad) + " is none of " + join(words);
  });
}

CLI::Validator FileName() {
  return checking([](const std::string& text) {
    if (text.empty()) return std::string("needs a file name");
    if (text[0] == '-') return in_quotes(text) + " is not a file name (one that begins with '-': ./" + visible(text) + ")";
    return std::string();
  });
}

namespace {

// True when a command-line word is an option, not a value: "-x", "--json";
// a lone "-" (standard input) and a negative number ("-1", "-.5,2,3") are values.
bool looks_like_option(const std::string& word) {
  if (word.size() < 2 || word[0] != '-') return false;
  const char c = word[1];
  return !((c >= '0' && c <= '9') || c == '.');
}

// CLI11 takes the word after an option that needs a value whatever it is, so
// "--svg --json" would write a file named "--json" and "--scen --index 3"
// would read one. The first such option, as a message; "" when there is none.
std::string option_taken_as_value(const CLI::App& app, int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--") break;  // the rest are positionals
    if (word.size() < 2 || word[0] != '-' || word.find('=') != std::string::npos) continue;
    const CLI::Option* o = app.get_option_no_throw(word);
    if (o == nullptr || o->get_items_expected_max() == 0) continue;  // unknown (CLI11 says so), or a flag
    const std::string value = argv[i + 1];
    if (looks_like_option(value)) {
      return word + " needs a value, not the option " + in_quotes(value);
    }
    ++i;  // the value, whatever it says
  }
  return {};
}

// Any message as one line: CLI11's own texts may span lines.
std::string one_line(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

}  // namespace

Parsed parse(CLI::App& app, int argc, char** argv, const std::string& what_positional) {
  Parsed p;
  p.text = option_taken_as_value(app, argc, argv);
  if (!p.text.empty()) {
    p.stop = true;
    p.exit_code = kExitBadInput;
    return p;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    p.stop = true;
    p.text = app.help();
  } catch (const CLI::CallForAllHelp&) {
    p.stop = true;
    p.text = app.help("", CLI::AppFormatMode::All);
  } catch (const CLI::CallForVersion& e) {
    p.stop = true;
    p.text = std::string(e.what()) + "\n";
  } catch (const CLI::ExtrasError& e) {
    p.stop = true;
    p.exit_code = 2;
    const std::vector<std::string> extra = app.remaining();
    if (extra.empty()) {
      p.text = one_line(e.what());
    } else if (extra.front().size() > 1 && extra.front()[0] == '-') {
      p.text = "unknown option " + visible(extra.front()) + " (see --help)";
    } else {
      p.text = "unexpected argument " + in_quotes(extra.front()) + ": only one " + what_positional + " is taken";
    }
  } catch (const CLI::ArgumentMismatch& e) {
    p.stop = true;
    p.exit_code = 2;
    p.text = one_line(e.what());
    // CLI11's wording of "--json=1" and of "--seed 1 --seed 2", in ours.
    const std::string flag_override = " was given a disallowed flag override";
    const std::string at_most = ": At Most 1 required but received ";
    const std::size_t f = p.text.find(flag_override);
    const std::size_t m = p.text.find(at_most);
    if (f != std::string::npos && f + flag_override.size() == p.text.size()) {
      p.text = "--" + p.text.substr(0, f) + " takes no value";
    } else if (m != std::string::npos) {
      p.text = p.text.substr(0, m) + ": given " + p.text.substr(m + at_most.size()) + " times; give it once";
    }
  } catch (const CLI::RequiredError& e) {
    p.stop = true;
    p.exit_code = 2;
    p.text = one_line(e.what()) + " (see --help)";
  } catch (const CLI::ParseError& e) {
    p.stop = true;
    p.exit_code = 2;
    p.text = one_line(e.what());
  }
  return p;
}

namespace detail {
namespace {
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables): set once by guarded_main, read by print_error
const char* g_tool = "mpso";
}  // namespace

// "TOOL: WHAT[: DETAIL]" with no allocation: it may be what failed. The
// detail (an exception's text) is escaped byte by byte, all but printable
// ASCII as \xHH: visible() would allocate.
void put_line(const char* what, const char* detail) {
  (void)std::fputs(g_tool, stderr);
  (void)std::fputs(": ", stderr);
  (void)std::fputs(what, stderr);
  if (detail != nullptr) {
    (void)std::fputs(": ", stderr);
    for (const char* c = detail; *c != '\0'; ++c) {
      const auto b = static_cast<unsigned char>(*c);
      if (b >= 0x20U && b < 0x7FU) {
        (void)std::fputc(b, stderr);
      } else {
        (void)std::fprintf(stderr, "\\x%02x", static_cast<unsigned>(b));
      }
    }
  }
  (void)std::fputs("\n", stderr);
}

namespace {

// An exception that leaves a noexcept function (a destructor, as the JSON
// library's under memory pressure) or is thrown while another is in flight
// ends in std::terminate, not in main's catch: still one line and exit 2,
// never an abort (134).
[[noreturn]] void on_terminate() noexcept {
  const char* what = "internal error";
  const char* detail = nullptr;
  try {
    if (const std::exception_ptr e = std::current_exception()) std::rethrow_exception(e);
  } catch (const std::bad_alloc&) {
    what = "out of memory";
  } catch (const std::exception& ex) {
    detail = ex.what();
  } catch (...) {
  }
  put_line(what, detail);
  std::_Exit(kExitBadInput);
}

}  // namespace

void guard(const char* tool) {
  g_tool = tool;
  std::set_terminate(on_terminate);
}

}  // namespace detail

int finish_stdout(const char* tool, int code) {
  errno = 0;
  const bool flush_failed = std::fflush(stdout) != 0;
  const int err = flush_failed ? errno : 0;  // an earlier write's error is gone by now
  const bool failed = flush_failed || std::ferror(stdout) != 0;
  // NOLINTNEXTLINE(cppcoreguidelines-owning-memory): stdout is not ours to own; closing it surfaces the last write error
  if (std::fclose(stdout) != 0 || failed) {
    const int e = failed ? err : errno;
    try {
      print_error(tool, std::string("cannot write to standard output") + (e != 0 ? std::string(": ") + std::strerror(e) : ""));
    } catch (...) {
      detail::put_line("cannot write to standard output");
    }
    return kExitOutputFailed;
  }
  return code;
}

}  // namespace mpso_host::cli
