// The trajectory CSV reader of `metrics`: values read exactly (against the numbers this
// test writes), dropouts and blank lines, and every bound refused at its boundary with the
// file and the line: non-finite and absurd values, the sample count, the line length, and
// /dev/zero.
#include <QtTest>

#include <cmath>
#include <string>

#include "egoreach/core/metrics/trajectory_csv.h"

using namespace egoreach;
using namespace egoreach::metrics;

class TestTrajectoryCsv : public QObject {
  Q_OBJECT
 private slots:
  void reads_samples_exactly();
  void dropouts_blank_lines_and_spaces();
  void malformed_lines_name_file_and_line_data();
  void malformed_lines_name_file_and_line();
  void values_at_their_bounds();
  void sample_count_is_bounded();
  void long_lines_and_devices_are_refused();
};

void TestTrajectoryCsv::reads_samples_exactly() {
  std::string text = "t,x,y,z\n";
  std::vector<std::array<double, 4>> written;
  for (int i = 0; i < 500; ++i) {
    const std::array<double, 4> v = {i / 90.0, std::sin(i * 0.1), -1.0 / (i + 1), i * 1e-3};
    written.push_back(v);
    char line[160];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", v[0], v[1], v[2], v[3]);
    text += line;
  }
  auto t = parse_trajectory_csv(text, "reach.csv");
  QVERIFY2(t.ok(), t.ok() ? "" : t.error().c_str());
  QCOMPARE(t.value().size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    QCOMPARE(t.value()[i].time_s, written[i][0]);
    QCOMPARE(t.value()[i].position_m.x, written[i][1]);
    QCOMPARE(t.value()[i].position_m.y, written[i][2]);
    QCOMPARE(t.value()[i].position_m.z, written[i][3]);
  }
}

void TestTrajectoryCsv::dropouts_blank_lines_and_spaces() {
  auto t = parse_trajectory_csv(" t , x , y , z \r\n\n0, 1, nan, 2\r\n\n0.01,NaN,,3\n0.02 ,4,5,6",
                                "d.csv");
  QVERIFY2(t.ok(), t.ok() ? "" : t.error().c_str());
  QCOMPARE(t.value().size(), std::size_t{3});
  QVERIFY(std::isnan(t.value()[0].position_m.y));
  QVERIFY(std::isnan(t.value()[1].position_m.x) && std::isnan(t.value()[1].position_m.y));
  QCOMPARE(t.value()[1].position_m.z, 3.0);
  QCOMPARE(t.value()[2].time_s, 0.02);
  QCOMPARE(t.value()[2].position_m.z, 6.0);
}

void TestTrajectoryCsv::malformed_lines_name_file_and_line_data() {
  QTest::addColumn<QString>("text");
  QTest::addColumn<QString>("expected");
  auto row = [](const char* name, const char* text, const char* expected) {
    QTest::newRow(name) << QString(text) << QString(expected);
  };
  row("empty", "", "m.csv:1: empty file");
  row("blank", "\n\n", "m.csv:2: empty file");
  row("header", "time,x,y,z\n", "m.csv:1: expected the header 't,x,y,z', got 'time,x,y,z'");
  row("header with more", "t,x,y,z,w\n", "m.csv:1: expected the header");
  row("word", "t,x,y,z\n0,0,0,0\n0.1,0,zero,0\n", "m.csv:3: 'zero' is not a number");
  row("short", "t,x,y,z\n0,0,0\n", "m.csv:2: expected 4 values (t,x,y,z), got 3");
  row("long", "t,x,y,z\n0,0,0,0,0\n", "m.csv:2: expected 4 values (t,x,y,z), got more");
  row("inf", "t,x,y,z\n0,inf,0,0\n", "m.csv:2: 'inf' is beyond 1 km");
  row("1e308", "t,x,y,z\n0,0,1e308,0\n", "m.csv:2: '1e308' is beyond 1 km");
  row("-1e308 time", "t,x,y,z\n-1e308,0,0,0\n", "m.csv:2: '-1e308' is beyond 1e10 s");
  row("overflow", "t,x,y,z\n0,1e400,0,0\n", "m.csv:2: '1e400' is not a number");
  row("negative nan", "t,x,y,z\n0,-nan,0,0\n", "m.csv:2: '-nan' is not a number");
  row("control bytes", "t,x,y,z\n0,\x1b[2J,0,0\n", "m.csv:2: '\\x1b[2J' is not a number");
}

void TestTrajectoryCsv::malformed_lines_name_file_and_line() {
  QFETCH(QString, text);
  QFETCH(QString, expected);
  auto t = parse_trajectory_csv(text.toStdString(), "m.csv");
  QVERIFY(!t.ok());
  QVERIFY2(t.error().rfind(expected.toStdString(), 0) == 0, t.error().c_str());
}

void TestTrajectoryCsv::values_at_their_bounds() {
  auto edge = parse_trajectory_csv("t,x,y,z\n1e10,1000,-1000,-0\n-1e10,0,0,0\n", "b.csv");
  QVERIFY2(edge.ok(), edge.ok() ? "" : edge.error().c_str());
  QCOMPARE(edge.value()[0].position_m.x, 1000.0);
  QVERIFY(!parse_trajectory_csv("t,x,y,z\n0,1000.000001,0,0\n", "b.csv").ok());
  QVERIFY(!parse_trajectory_csv("t,x,y,z\n1.0000001e10,0,0,0\n", "b.csv").ok());
  // A field of a megabyte is quoted by its first 40 bytes.
  const std::string huge(4000, '9');
  auto quoted = parse_trajectory_csv("t,x,y,z\n0," + huge + "x,0,0\n", "b.csv");
  QVERIFY(!quoted.ok());
  QCOMPARE(quoted.error(), "b.csv:2: '" + std::string(40, '9') + "'... is not a number");
}

void TestTrajectoryCsv::sample_count_is_bounded() {
  std::string text = "t,x,y,z\n";
  for (int i = 0; i < kTrajectoryCsvMaxSamples; ++i)
    text += "0,0,0,0\n";
  QVERIFY(parse_trajectory_csv(text, "n.csv").ok());
  text += "\n0,0,0,0\n";  // the sample after a blank line, line 100003
  auto over = parse_trajectory_csv(text, "n.csv");
  QVERIFY(!over.ok());
  QCOMPARE(over.error(),
           std::string("n.csv:100003: more than 100000 samples (the limit for a trajectory file)"));
}

void TestTrajectoryCsv::long_lines_and_devices_are_refused() {
  auto line = parse_trajectory_csv("t,x,y,z\n0,0,0," + std::string(5000, '0') + "\n", "l.csv");
  QVERIFY(!line.ok());
  QCOMPARE(line.error(),
           std::string("l.csv:2: line longer than 4 KiB (the limit for a trajectory file)"));
  auto zero = read_trajectory_csv_file("/dev/zero");
  QVERIFY(!zero.ok());
  QCOMPARE(zero.error(),
           std::string("/dev/zero:1: line longer than 4 KiB (the limit for a trajectory file)"));
}

QTEST_APPLESS_MAIN(TestTrajectoryCsv)
#include "test_trajectory_csv.moc"
