// The one CSV reader's rules (io/csv.hpp) and its errors' file, line, column and field.
#include "allmin/io/csv.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "allmin/io/input_error.hpp"

namespace allmin {
namespace {

// The error of reading every row of `text` as numbers.
InputError read_error(const std::string& text) {
  std::istringstream in(text);
  CsvReader csv(in, "t.csv");
  try {
    csv.read_header("time,...");
    while (csv.next_row()) {
      csv.require_header_length();
      for (size_t c = 0; c < csv.fields().size(); ++c) csv.number(c, csv.header()[c]);
    }
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", {}, "", "");
}

TEST(Csv, TrimsUnquotesAndKeepsEmptyFields) {
  std::vector<CsvField> f;
  split_csv_line(" a ,\t\"b c\" ,,d,", f);
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].text, "a");
  EXPECT_EQ(f[0].column, 2);
  EXPECT_EQ(f[1].text, "b c");
  EXPECT_EQ(f[1].column, 6);
  EXPECT_EQ(f[2].text, "");
  EXPECT_EQ(f[3].text, "d");
  EXPECT_EQ(f[3].column, 14);
  EXPECT_EQ(f[4].text, "");
  EXPECT_EQ(trim(" \t x y\t "), "x y");
  EXPECT_EQ(trim(" \t "), "");
}

TEST(Csv, SkipsBomBlankAndCommentLinesAndCarriageReturns) {
  std::istringstream in(
      "\xEF\xBB\xBF# a comment\r\ntime, u\r\n\r\n   \n0,+0.5\r\n# more\n1,1e-3\n");
  CsvReader csv(in, "t.csv");
  const std::vector<std::string> header = csv.read_header("time,...");
  EXPECT_EQ(header, (std::vector<std::string>{"time", "u"}));
  EXPECT_EQ(csv.line(), 2);
  ASSERT_TRUE(csv.next_row());
  EXPECT_EQ(csv.line(), 5);
  EXPECT_EQ(csv.number(0, "time"), 0.0);
  EXPECT_EQ(csv.number(1, "u"), 0.5);
  ASSERT_TRUE(csv.next_row());
  EXPECT_EQ(csv.line(), 7);
  EXPECT_EQ(csv.number(1, "u"), 1e-3);
  EXPECT_FALSE(csv.next_row());
}

TEST(Csv, ErrorsNameFileLineColumnAndField) {
  EXPECT_STREQ(read_error("time,u\n0,1\n1, abc\n").what(),
               "t.csv:3:4: error: u: 'abc' is not a number");
  EXPECT_STREQ(read_error("time,u\n0,nan\n").what(),
               "t.csv:2:3: error: u: 'nan' is not a finite number");
  EXPECT_STREQ(read_error("time,u\n0,1e400\n").what(),
               "t.csv:2:3: error: u: '1e400' is out of the range of a double");
  EXPECT_STREQ(read_error("time,u\n0,\n").what(), "t.csv:2:3: error: u: empty value");
  EXPECT_STREQ(read_error("time,u\n0\n").what(),
               "t.csv:2:2: error: the row has 1 field, the header has 2");
  EXPECT_STREQ(read_error("time,u\n0,1,2\n").what(),
               "t.csv:2:5: error: the row has 3 fields, the header has 2");
  EXPECT_STREQ(read_error("\n# only a comment\n").what(),
               "t.csv: error: empty file; expected a header line time,...");
}

}  // namespace
}  // namespace allmin
