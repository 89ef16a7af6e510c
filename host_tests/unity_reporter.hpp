// A doctest reporter that prints Unity-compatible results, so tools that read
// Unity output (CI parsers, test dashboards) understand the suite:
//
//   <file>:<line>:<test>:PASS
//   <file>:<line>:<test>:FAIL: <message>     (line of the first failed assertion)
//   <file>:<line>:<test>:IGNORE              (test cases with doctest::skip())
//   -----------------------
//   N Tests M Failures K Ignored
//   OK | FAIL
//
// Select it with --reporters=unity (the targets' test main selects it by
// default). Including this header registers it; include it in one file only.
#pragma once

#include <doctest/doctest.h>

#include <ostream>

namespace mpso_test {

class UnityReporter : public doctest::IReporter {
 public:
  explicit UnityReporter(const doctest::ContextOptions& options) : out_(*options.cout) {}

  void report_query(const doctest::QueryData&) override {}

  void test_run_start() override {
    tests_ = 0;
    failures_ = 0;
    ignored_ = 0;
  }

  void test_run_end(const doctest::TestRunStats&) override {
    out_ << "\n-----------------------\n"
         << tests_ << " Tests " << failures_ << " Failures " << ignored_ << " Ignored \n"
         << (failures_ == 0U ? "OK" : "FAIL") << "\n";
    out_.flush();
  }

  void test_case_start(const doctest::TestCaseData& tc) override {
    current_ = &tc;
    have_failure_ = false;
    failure_line_ = tc.m_line;
    failure_message_ = "";
  }
  void test_case_reenter(const doctest::TestCaseData&) override {}

  void test_case_end(const doctest::CurrentTestCaseStats& stats) override {
    ++tests_;
    if (stats.testCaseSuccess) {
      line_prefix(*current_, current_->m_line);
      out_ << "PASS\n";
      return;
    }
    ++failures_;
    line_prefix(*current_, have_failure_ ? failure_line_ : current_->m_line);
    out_ << "FAIL: ";
    if (have_failure_) {
      write_clean(failure_message_.c_str());
    } else {
      out_ << "test case failed (flags " << stats.failure_flags << ")";
    }
    out_ << "\n";
  }

  void test_case_exception(const doctest::TestCaseException& e) override {
    record_failure(current_->m_line, "exception: ", e.error_string.c_str());
  }

  void subcase_start(const doctest::SubcaseSignature&) override {}
  void subcase_end() override {}

  void log_assert(const doctest::AssertData& a) override {
    if (!a.m_failed) return;
    doctest::String text = doctest::String(doctest::assertString(a.m_at)) + "( " + a.m_expr + " )";
    if (a.m_decomp.size() > 0U) text += doctest::String(" with values ") + a.m_decomp;
    record_failure(static_cast<unsigned>(a.m_line), "", text.c_str());
  }

  void log_message(const doctest::MessageData& m) override {
    // FAIL()/FAIL_CHECK() messages fail the test; WARN/MESSAGE do not.
    if ((m.m_severity & (doctest::assertType::is_check | doctest::assertType::is_require)) == 0) return;
    record_failure(static_cast<unsigned>(m.m_line), "", m.m_string.c_str());
  }

  void test_case_skipped(const doctest::TestCaseData& tc) override {
    if (!tc.m_skip) return;  // filtered out by the command line: not part of this run
    ++tests_;
    ++ignored_;
    line_prefix(tc, tc.m_line);
    out_ << "IGNORE\n";
  }

 private:
  void record_failure(unsigned line, const char* prefix, const char* text) {
    if (have_failure_) return;  // Unity reports the first failure of a test
    have_failure_ = true;
    failure_line_ = line;
    failure_message_ = doctest::String(prefix) + text;
  }

  void line_prefix(const doctest::TestCaseData& tc, unsigned line) {
    out_ << tc.m_file.c_str() << ":" << line << ":";
    write_clean(tc.m_name, true);
    out_ << ":";
  }

  // One result per line, fields separated by ':': keep both out of the text.
  void write_clean(const char* s, bool is_name = false) {
    for (; *s != '\0'; ++s) out_ << (*s == '\n' || *s == '\r' ? ' ' : (*s == ':' && is_name ? '_' : *s));
  }

  std::ostream& out_;
  const doctest::TestCaseData* current_ = nullptr;
  bool have_failure_ = false;
  unsigned failure_line_ = 0;
  doctest::String failure_message_;
  unsigned tests_ = 0;
  unsigned failures_ = 0;
  unsigned ignored_ = 0;
};

}  // namespace mpso_test

DOCTEST_REGISTER_REPORTER("unity", 0, mpso_test::UnityReporter);
