// egoreach-cli metrics end to end: a minimum-jerk reach written as CSV (the closed form is
// computed here), the JSON printed by the built executable checked against closed-form
// values and stating its rules, a noisy two-submovement reach read as the patient made it,
// and malformed input files reported with their file and line.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>

class TestCliMetrics : public QObject {
  Q_OBJECT
 private slots:
  void minimum_jerk_reach_from_csv();
  void dropouts_in_the_file_are_counted();
  void noisy_reach_with_a_slow_first_submovement();
  void malformed_files_name_file_and_line();
  void usage_errors();
};

namespace {

struct Run {
  int exit_code = -1;
  QByteArray out;
  QString err;
};

Run run_cli(const QStringList& args) {
  QProcess process;
  process.start(QStringLiteral(EGOREACH_BIN_DIR "/egoreach-cli"), QStringList{"metrics"} + args);
  Run run;
  if (!process.waitForStarted(10000) || !process.waitForFinished(30000))
    return run;
  run.exit_code = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -2;
  run.out = process.readAllStandardOutput();
  run.err = QString::fromUtf8(process.readAllStandardError());
  return run;
}

QString write_file(const QTemporaryDir& dir, const char* name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    qFatal("cannot write %s", qPrintable(path));
  file.write(text);
  return path;
}

// D = 0.3 m along a diagonal in T = 0.8 s starting at 0.2 s, sampled at 100 Hz for 1.4 s:
// x(u) = D (10u^3 - 15u^4 + 6u^5). `dropout_every`: every n-th sample's y is "nan".
QByteArray reach_csv(int dropout_every = 0) {
  QByteArray csv = "t,x,y,z\n";
  const double D = 0.3, T = 0.8;
  for (int i = 0; i <= 140; ++i) {
    const double t = i * 0.01;
    const double u = std::clamp((t - 0.2) / T, 0.0, 1.0);
    const double s = D * u * u * u * (10 - 15 * u + 6 * u * u);
    const double x = 0.1 + s * 0.6, y = 1.0 + s * 0.8, z = -0.2;
    const bool drop = dropout_every > 0 && i % dropout_every == 3;
    csv += QByteArray::number(t, 'g', 17) + "," + QByteArray::number(x, 'g', 17) + "," +
           (drop ? QByteArray("nan") : QByteArray::number(y, 'g', 17)) + "," +
           QByteArray::number(z, 'g', 17) + "\n";
  }
  return csv;
}

}  // namespace

void TestCliMetrics::minimum_jerk_reach_from_csv() {
  QTemporaryDir dir;
  const Run run = run_cli({"--in", write_file(dir, "reach.csv", reach_csv())});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  QJsonParseError error;
  const QJsonObject json = QJsonDocument::fromJson(run.out, &error).object();
  QVERIFY2(error.error == QJsonParseError::NoError, qPrintable(error.errorString()));
  const double D = 0.3, T = 0.8;
  // Peak 1.875 D / T at the midpoint (a sample at 100 Hz).
  QVERIFY(std::abs(json["peak_speed"].toDouble() - 1.875 * D / T) < 0.002);
  QCOMPARE(json["speed_peaks"].toInt(), 1);
  QVERIFY(std::abs(json["path_length_ratio"].toDouble() - 1.0) < 1e-6);
  // 5 % rule: movement from u0 to 1 - u0, 16 u0^2 (1 - u0)^2 = 0.05, to a sample each side.
  const double u0 = (1.0 - std::sqrt(1.0 - std::sqrt(0.05))) / 2.0;
  QVERIFY(std::abs(json["movement_time"].toDouble() - T * (1.0 - 2.0 * u0)) <= 0.0201);
  // LDLJ on that window: -ln(W^3 / v_peak^2 * 3600 D^2 / T^5 [F(1 - u0) - F(u0)]),
  // F(u) = u - 6u^2 + 16u^3 - 18u^4 + 7.2u^5, W = T (1 - 2 u0); at 100 Hz to a few 0.01.
  const auto F = [](double u) {
    return u - 6 * u * u + 16 * std::pow(u, 3) - 18 * std::pow(u, 4) + 7.2 * std::pow(u, 5);
  };
  const double W = T * (1.0 - 2.0 * u0), vpeak = 1.875 * D / T;
  const double ldlj = -std::log(std::pow(W, 3) / (vpeak * vpeak) * 3600.0 * D * D / std::pow(T, 5) *
                                (F(1.0 - u0) - F(u0)));
  QVERIFY2(std::abs(json["ldlj"].toDouble() - ldlj) < 0.08,
           qPrintable(QString("%1 vs %2").arg(json["ldlj"].toDouble()).arg(ldlj)));
  // A single minimum-jerk bell is near the smoothest SPARC (about -1.4 to -1.6).
  const double sparc = json["sparc"].toDouble();
  QVERIFY2(sparc < -1.3 && sparc > -1.8, qPrintable(QString::number(sparc)));
  QVERIFY(json["onset_rule"].toString().contains("5% of peak speed for at least 0.1 s"));
  QCOMPARE(json["onset_min_duration"].toDouble(), 0.1);
  QCOMPARE(json["filter"].toString(),
           QString("zero-phase 2nd-order Butterworth low-pass at 6 Hz (forwards and backwards)"));
  QCOMPARE(json["filter_cutoff_hz"].toDouble(), 6.0);
  QVERIFY(json["peak_rule"].toString().contains("prominence >= 10% of peak speed"));
  QCOMPARE(json["peak_min_prominence_fraction"].toDouble(), 0.1);
  QCOMPARE(json["sparc_parameters"].toObject()["pad_level"].toInt(), 4);
  QCOMPARE(json["sparc_parameters"].toObject()["cutoff_hz"].toDouble(), 10.0);
  QCOMPARE(json["sparc_parameters"].toObject()["amplitude_threshold"].toDouble(), 0.05);
  QCOMPARE(json["dropped_samples"].toInt(), 0);
}

void TestCliMetrics::dropouts_in_the_file_are_counted() {
  QTemporaryDir dir;
  const Run clean = run_cli({"--in", write_file(dir, "clean.csv", reach_csv())});
  const Run holed = run_cli({"--in", write_file(dir, "holed.csv", reach_csv(10))});
  QVERIFY2(holed.exit_code == 0, qPrintable(holed.err));
  const QJsonObject a = QJsonDocument::fromJson(clean.out).object();
  const QJsonObject b = QJsonDocument::fromJson(holed.out).object();
  QCOMPARE(b["dropped_samples"].toInt(), 14);  // i = 3, 13, ..., 133
  QVERIFY(std::abs(b["longest_gap"].toDouble() - 0.02) < 1e-9);
  QVERIFY(std::abs(b["peak_speed"].toDouble() - a["peak_speed"].toDouble()) < 0.01);
  QCOMPARE(b["speed_peaks"].toInt(), 1);
}

void TestCliMetrics::noisy_reach_with_a_slow_first_submovement() {
  // 90 Hz: a slow primary movement (0.1 m in 1 s from 0.3 s), a stop, a faster correction
  // (0.2 m in 0.5 s from 1.7 s), with 0.3 mm of Gaussian noise on every coordinate. Both
  // submovements are found and the reach lasts from the first one's rise (where it crosses
  // 5 % of the correction's peak, 20 % of its own) to the correction's end, as without the
  // noise: 1.742 s (closed form), within 2 samples.
  quint64 state = 99;
  const auto uniform = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) + 0.5) * 0x1.0p-53;
  };
  const auto gaussian = [&]() {
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * 3.141592653589793 * uniform());
  };
  const auto min_jerk = [](double t, double start, double T, double D) {
    const double u = std::clamp((t - start) / T, 0.0, 1.0);
    return D * u * u * u * (10 - 15 * u + 6 * u * u);
  };
  const auto reach = [&](double noise_m) {
    QByteArray csv = "t,x,y,z\n";
    for (int i = 0; i <= 225; ++i) {
      const double t = i / 90.0;
      const double x = min_jerk(t, 0.3, 1.0, 0.1) + min_jerk(t, 1.7, 0.5, 0.2);
      csv += QByteArray::number(t, 'g', 17) + "," +
             QByteArray::number(x + noise_m * gaussian(), 'g', 17) + "," +
             QByteArray::number(1.0 + noise_m * gaussian(), 'g', 17) + "," +
             QByteArray::number(noise_m * gaussian(), 'g', 17) + "\n";
    }
    return csv;
  };
  QTemporaryDir dir;
  const QString noisy_path = write_file(dir, "noisy.csv", reach(3e-4));
  const Run run = run_cli({"--in", noisy_path});
  QVERIFY2(run.exit_code == 0, qPrintable(run.err));
  const QJsonObject json = QJsonDocument::fromJson(run.out).object();
  QCOMPARE(json["speed_peaks"].toInt(), 2);
  const auto rise = [](double fraction) {
    return (1.0 - std::sqrt(1.0 - std::sqrt(fraction))) / 2.0;
  };
  const double onset = 0.3 + rise(0.2), offset = 1.7 + (1.0 - rise(0.05)) * 0.5;
  QVERIFY2(
      std::abs(json["onset_time"].toDouble() - onset) <= 2.01 / 90.0,
      qPrintable(QString("onset %1, expected %2").arg(json["onset_time"].toDouble()).arg(onset)));
  QVERIFY2(std::abs(json["movement_time"].toDouble() - (offset - onset)) <= 2.01 / 90.0,
           qPrintable(QString::number(json["movement_time"].toDouble())));
  // The smoothness of the two submovements, not of the noise: SPARC and LDLJ within 0.05
  // and 0.5 of the same reach without noise (measured: 0.01 and 0.08).
  const Run clean_run = run_cli({"--in", write_file(dir, "clean.csv", reach(0.0))});
  QVERIFY2(clean_run.exit_code == 0, qPrintable(clean_run.err));
  const QJsonObject clean = QJsonDocument::fromJson(clean_run.out).object();
  QVERIFY(std::abs(json["sparc"].toDouble() - clean["sparc"].toDouble()) < 0.05);
  QVERIFY2(
      std::abs(json["ldlj"].toDouble() - clean["ldlj"].toDouble()) < 0.5,
      qPrintable(QString("%1 vs %2").arg(json["ldlj"].toDouble()).arg(clean["ldlj"].toDouble())));
  // Without the filter the noise's jerk swamps the reach's (LDLJ -15.5 against -8.6).
  const Run raw = run_cli({"--in", noisy_path, "--filter-cutoff", "0"});
  QVERIFY2(raw.exit_code == 0, qPrintable(raw.err));
  const QJsonObject unfiltered = QJsonDocument::fromJson(raw.out).object();
  QCOMPARE(unfiltered["filter"].toString(), QString("no filter: positions as tracked"));
  QCOMPARE(unfiltered["filter_cutoff_hz"].toDouble(), 0.0);
  QVERIFY(unfiltered["ldlj"].toDouble() < clean["ldlj"].toDouble() - 3.0);
}

void TestCliMetrics::malformed_files_name_file_and_line() {
  QTemporaryDir dir;
  const QString bad_header = write_file(dir, "header.csv", "time,x,y,z\n0,0,0,0\n");
  Run run = run_cli({"--in", bad_header});
  QVERIFY(run.exit_code != 0);
  QVERIFY2(run.err.contains(bad_header + ":1:"), qPrintable(run.err));
  QVERIFY(run.out.isEmpty());

  const QString bad_number =
      write_file(dir, "number.csv", "t,x,y,z\n0,0,0,0\n0.01,0,0,0\n0.02,0,zero,0\n");
  run = run_cli({"--in", bad_number});
  QVERIFY(run.exit_code != 0);
  QVERIFY2(run.err.contains(bad_number + ":4:") && run.err.contains("zero"), qPrintable(run.err));

  const QString short_line = write_file(dir, "short.csv", "t,x,y,z\n0,0,0,0\n0.01,0,0\n");
  run = run_cli({"--in", short_line});
  QVERIFY2(run.exit_code != 0 && run.err.contains(short_line + ":3:"), qPrintable(run.err));

  // A well-formed file that cannot be analysed: the message names the file and the gap.
  QByteArray gap = "t,x,y,z\n";
  for (int i = 0; i < 30; ++i)
    gap += QByteArray::number(i * 0.01 + (i >= 15 ? 0.5 : 0.0)) + "," +
           QByteArray::number(i * 0.01) + ",0,0\n";
  const QString gap_path = write_file(dir, "gap.csv", gap);
  run = run_cli({"--in", gap_path});
  QVERIFY2(run.exit_code != 0 && run.err.contains(gap_path) && run.err.contains("gap"),
           qPrintable(run.err));

  run = run_cli({"--in", dir.filePath("missing.csv")});
  QVERIFY2(run.exit_code != 0 && run.err.contains("missing.csv"), qPrintable(run.err));
}

void TestCliMetrics::usage_errors() {
  QCOMPARE(run_cli({}).exit_code, 2);
  QCOMPARE(run_cli({"--in", "x.csv", "--bogus", "1"}).exit_code, 2);
  QCOMPARE(run_cli({"--in", "x.csv", "--onset-threshold", "abc"}).exit_code, 2);
  QCOMPARE(run_cli({"--in", "x.csv", "--filter-cutoff", "-1"}).exit_code, 2);
}

QTEST_GUILESS_MAIN(TestCliMetrics)
#include "test_cli_metrics.moc"
