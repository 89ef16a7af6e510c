// What every host tool's command line (CLI11) shares: strict value
// validators, the version, and the rule that an error reaches the user as
// one line. Used by mpso-plan, mpso-convert, mpso-worldgen and mpso-bench;
// cli_support.cpp holds the code.
//
// CLI11 converts integers with strtoll(..., base 0) ("010" is octal, "0x10"
// hex) and reals with strtold ("nan", "inf" and hex floats pass), so every
// number goes through a validator here first: the whole text must be a
// decimal number in range, and the validator rewrites it in a form CLI11's
// own conversion reads back exactly (canonical decimal, or hex for reals).
//
// Every tool's main is guarded_main() below: the exit statuses every tool
// shares, one line on stderr for every error (escaped by visible()), and
// standard output checked at the end.
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "mpso/version.hpp"

namespace mpso_host::cli {

inline constexpr const char* kVersion = MPSO_VERSION_STRING;

// The exit statuses every tool shares (mpso-plan adds 3, no path).
inline constexpr int kExitOk = 0;
inline constexpr int kExitOutputFailed = 1;  // a file or standard output could not be written
inline constexpr int kExitBadInput = 2;      // bad arguments or input, or not enough memory for them

// A value from the command line, quoted for a message: visible(), so a
// newline in it cannot split the line.
std::string in_quotes(const std::string& s);

// The one way an error reaches the user: "TOOL: MESSAGE", one line on stderr.
void print_error(const char* tool, const std::string& message);

// "mpso-plan 0.2.0": what --version prints.
std::string version_line(const char* tool);

// Exactly `n` finite decimal numbers separated by commas: "1,2.5,-3".
bool parse_reals(const std::string& s, int n, double* out);

// A number as people write it: 2, 0.5, 1e+06 (for messages).
std::string number_text(double v);

// "a, b, c".
std::string join(const std::vector<std::string>& words);

// The validators of the tools' options (named as what they accept), each
// with its message for a bad value.
//
// An integer in [lo, hi]; the text is rewritten in canonical decimal.
CLI::Validator Integer(long long lo, long long hi);

// A finite decimal number in [lo, hi] (`unit` names it in messages:
// "degrees", or ""); the text is rewritten as a hex float, which CLI11's
// strtold reads exactly.
CLI::Validator Real(double lo, double hi, const std::string& unit);

// Exactly n comma-separated finite numbers; `what` describes them ("X,Y,Z (three numbers, metres)").
CLI::Validator Reals(int n, const std::string& what);

// A comma-separated list of integers, each in [lo, hi], at least one.
CLI::Validator IntegerList(long long lo, long long hi);

// A comma-separated list of finite numbers, each in [lo, hi], at least one.
CLI::Validator RealList(double lo, double hi, const std::string& unit);

// The numbers of a list the validators above accepted.
std::vector<long long> integer_list(const std::string& text);
std::vector<double> real_list(const std::string& text);

// One of a few words.
CLI::Validator OneOf(std::vector<std::string> words, const std::string& what);

// A comma-separated list of words from `words`, at least one.
CLI::Validator WordList(std::vector<std::string> words);

// A file name that is not empty and does not begin with '-': "--svg --json"
// must not write a file named "--json", and "--svg -" would suggest standard
// output, which --svg does not write (a file named so: ./-name).
CLI::Validator FileName();

// How a parse ended: go on, or stop with `exit_code` after printing `text`
// (stdout for --help and --version, else one line of error).
struct Parsed {
  bool stop = false;
  int exit_code = 0;
  std::string text;  // help or version text (exit 0), else the error line's message
};

// Runs app.parse(); --help prints app.help() and `epilogue`, --version the
// version line. `what_positional` names the positional for "unexpected argument" messages.
Parsed parse(CLI::App& app, int argc, char** argv, const std::string& what_positional);

// Standard output at the end of a run: a result that did not reach its reader
// must not look like success, and a full disk or a failed close shows only at
// the flush or the close, not at printf. Returns `code`, or
// kExitOutputFailed after one line on stderr.
int finish_stdout(const char* tool, int code);

namespace detail {
// Names `tool` in the lines below, and makes std::terminate one of them
// (exit 2) rather than an abort.
void guard(const char* tool);
// "TOOL: WHAT[: DETAIL]" with no allocation: it may be what failed.
void put_line(const char* what, const char* detail = nullptr);
}  // namespace detail

// Every tool's main: runs `run`, turns any exception (std::bad_alloc above
// all: an input may claim more memory than there is) into one line and exit
// 2, and checks standard output at the end (finish_stdout).
template <class Run>
int guarded_main(const char* tool, Run run, int argc, char** argv) {
  detail::guard(tool);
  int code = kExitBadInput;
  try {
    code = run(argc, argv);
  } catch (const std::bad_alloc&) {
    detail::put_line("out of memory");
  } catch (const std::exception& ex) {
    detail::put_line("internal error", ex.what());
  } catch (...) {
    detail::put_line("internal error");
  }
  return finish_stdout(tool, code);
}

}  // namespace mpso_host::cli
