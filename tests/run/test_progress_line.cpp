// The progress line of a run (run/progress_line.hpp): on a terminal one line rewritten in place
// and closed by a newline; in a log (stderr a file or a pipe) whole lines, each one a complete
// record, at the log interval; nothing when off.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "run/progress_line.hpp"

namespace wheelsoil {
namespace {

std::string contents(std::FILE* f) {
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += char(c);
  return s;
}

TEST(ProgressLine, ALogGetsWholeLinesAtItsInterval) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine p(ProgressMode::log, f, std::chrono::milliseconds(0));
    p.update(0.01, 0.04, 10);
    p.update(0.02, 0.04, 20);
    p.finish();
  }
  const std::string s = contents(f);
  std::fclose(f);
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;  // no carriage return in a file
  // Two updates, two records, each ending its line: the percentage of t / end_time.
  EXPECT_NE(s.find("wheelsoil: progress:  t = 0.01000 s ( 25.0 %)"), std::string::npos) << s;
  EXPECT_NE(s.find("t = 0.02000 s ( 50.0 %)"), std::string::npos) << s;
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 2) << s;
}

TEST(ProgressLine, ALogIsQuietBetweenIntervals) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressLine p(ProgressMode::log, f, std::chrono::hours(1));
  for (int i = 0; i < 100; ++i) p.update(0.001 * i, 0.1, i);
  p.finish();
  EXPECT_EQ(contents(f), "");  // the first line is due one interval after the start
  std::fclose(f);
}

TEST(ProgressLine, ATerminalLineIsRewrittenAndClosed) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressLine p(ProgressMode::terminal, f);
  std::this_thread::sleep_for(std::chrono::milliseconds(260));  // past the 250 ms between rewrites
  p.update(0.05, 0.1, 100);
  p.update(0.06, 0.1, 120);  // within 250 ms of the last: not printed
  p.finish();
  const std::string s = contents(f);
  std::fclose(f);
  EXPECT_EQ(s.rfind("\r  t = 0.05000 s ( 50.0 %)", 0), 0u) << s;
  EXPECT_EQ(s.find("0.06000"), std::string::npos) << s;
  EXPECT_EQ(s.back(), '\n');
}

TEST(ProgressLine, OffPrintsNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  ProgressLine p(ProgressMode::off, f, std::chrono::milliseconds(0));
  p.update(0.05, 0.1, 100);
  p.finish();
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace wheelsoil
