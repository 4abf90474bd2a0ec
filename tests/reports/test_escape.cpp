// Escaping of untrusted strings: HTML, Markdown, file stems, terminals, and gnuplot
// strings checked against the real gnuplot (no command runs, the text survives).
#include <gtest/gtest.h>

#include "report_fixtures.hpp"
#include "reports/escape.hpp"
#include "reports/process.hpp"

namespace fbvv::report {
namespace {

using testing::ScratchDir;
namespace fs = std::filesystem;

TEST(Escape, HtmlEscapesAllFiveAndDropsControls) {
  EXPECT_EQ(html_escape("<a href=\"x\" title='y'>&amp;</a>"),
            "&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;amp;&lt;/a&gt;");
  EXPECT_EQ(html_escape("a\x1b[31mb\x07"
                        "c\nd"),
            "a[31mbc\nd");
  EXPECT_EQ(html_escape("µm²"), "µm²");
}

TEST(Escape, MarkdownShowsTextLiterally) {
  EXPECT_EQ(markdown_escape("a|b"), "a&#124;b");
  EXPECT_EQ(markdown_escape("`x`"), "&#96;x&#96;");
  EXPECT_EQ(markdown_escape("<b>&"), "&lt;b&gt;&amp;");
  EXPECT_EQ(markdown_escape("**b** _i_ [l](u) ![i](s) \\ ~~s~~ $x$"),
            "\\*\\*b\\*\\* \\_i\\_ \\[l\\](u) !\\[i\\](s) \\\\ \\~\\~s\\~\\~ \\$x\\$");
  EXPECT_EQ(markdown_escape("f(x) # 1"), "f(x) # 1");
  EXPECT_EQ(markdown_escape("line\nbreak"), "line break");
  EXPECT_EQ(markdown_escape("# h", true), "\\# h");
  EXPECT_EQ(markdown_escape("- item", true), "\\- item");
  EXPECT_EQ(markdown_escape("12. item", true), "12\\. item");
  EXPECT_EQ(markdown_escape("+ x", true), "\\+ x");
  EXPECT_EQ(markdown_escape("0.1.0"), "0.1.0");  // inside a line: nothing to escape
  EXPECT_EQ(markdown_escape("t [s] 1.5e-3 a-b"), "t \\[s\\] 1.5e-3 a-b");  // mid-text kept
}

TEST(Escape, SafeFileStemsStayInOneFolder) {
  EXPECT_EQ(safe_file_stem("contact-hooke_1.2"), "contact-hooke_1.2");
  EXPECT_EQ(safe_file_stem("../../etc/passwd"), "_.._.._etc_passwd");
  EXPECT_EQ(safe_file_stem(".."), "_..");
  EXPECT_EQ(safe_file_stem("."), "_.");
  EXPECT_EQ(safe_file_stem(""), "_");
  EXPECT_EQ(safe_file_stem("-rf"), "_-rf");
  EXPECT_EQ(safe_file_stem("a b/c\\d`e'"), "a_b_c_d_e_");
  EXPECT_EQ(safe_file_stem("µ"), "__");  // two UTF-8 bytes
}

TEST(Escape, TerminalSafeHidesEscapeSequences) {
  EXPECT_EQ(terminal_safe("ok\x1b]0;title\x07\n"), "ok?]0;title??");
}

TEST(Escape, GnuplotStringsNeverContainAQuoteInsideALiteral) {
  const std::string e = gnuplot_string("it's ''' `x` \n");
  // Pieces are '...' literals joined by ."'". ; the only quotes are delimiters.
  EXPECT_EQ(e, "'it'.\"'\".'s '.\"'\".''.\"'\".''.\"'\".' \xE2\x80\x98x\xE2\x80\x98  '");
  EXPECT_EQ(e.find('`'), std::string::npos);
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

/// gnuplot evaluates each escaped string and prints it to a file: the printed text
/// must be the original (backquotes shown as U+2018, controls as spaces) and no
/// marker file may appear.
TEST(Escape, GnuplotStringsAreInertInRealGnuplot) {
  ScratchDir tmp;
  const auto attacks = testing::attacks((tmp.path() / "pwned").string());
  std::vector<std::string> inputs = attacks;
  inputs.push_back("plain µm² ε_0 {x}^2");
  inputs.push_back("''''");
  inputs.push_back("'");
  inputs.push_back("");
  const fs::path out = tmp.path() / "printed.txt";
  std::string script = "set print " + gnuplot_string(out.string()) + "\n";
  for (const auto& s : inputs) script += "print " + gnuplot_string(s) + "\n";
  // The same strings where the figures use them.
  script +=
      "set terminal svg\nset output " + gnuplot_string((tmp.path() / "f.svg").string()) + "\n";
  for (const auto& s : inputs)
    script += "set title " + gnuplot_string(s) + "\nset xlabel " + gnuplot_string(s) + "\n";
  script += "plot x title " + gnuplot_string(attacks[1]) + "\n";
  testing::spit(tmp.path() / "t.gp", script);
  const ProcessResult run =
      run_program({"gnuplot", "-d", (tmp.path() / "t.gp").string()}, tmp.path() / "gnuplot.log");
  ASSERT_TRUE(run.started) << run.error << " (gnuplot is a required dependency)";
  ASSERT_EQ(run.exit_code, 0) << testing::slurp(tmp.path() / "gnuplot.log");

  std::string expected;
  for (const auto& s : inputs) {
    std::string shown;
    for (char c : s) {
      if (c == '`')
        shown += "\xE2\x80\x98";
      else if (static_cast<unsigned char>(c) < 0x20)
        shown += ' ';
      else
        shown += c;
    }
    expected += shown + "\n";
  }
  EXPECT_EQ(testing::slurp(out), expected);
  for (const auto& e : fs::directory_iterator(tmp.path()))
    EXPECT_EQ(e.path().filename().string().find("pwned"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace fbvv::report
