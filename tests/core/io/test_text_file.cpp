// read_text_file and check_text_limits: exact content within the limits, a refusal naming
// the file (and the line) beyond them, at the boundary byte, for regular files, pipes and
// devices; memory bounded whatever the input (/dev/zero, a 2 GB file, a 100 MB line); the
// line accounting against a brute-force reference on random texts.
#include <QtTest>

#include <unistd.h>

#include <random>
#include <string>
#include <thread>

#include "../support/file_fixtures.h"
#include "../support/peak_memory.h"
#include "egoreach/core/io/text_file.h"

using namespace egoreach;
using namespace egoreach::test;

class TestTextFile : public QObject {
  Q_OBJECT
 private slots:
  void reads_a_file_exactly();
  void limits_hold_at_the_boundary_byte();
  void folder_and_missing_file_are_named();
  void dev_zero_is_refused_at_its_first_line_with_bounded_memory();
  void huge_files_are_refused_with_bounded_memory();
  void pipes_are_read_like_files();
  void line_accounting_matches_a_brute_force_reference();
  void sizes_read_as_people_write_them();

 private:
  std::string write(const char* name, const std::string& content) {
    const std::string path = dir_.filePath(name).toStdString();
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(content.data(), static_cast<qint64>(content.size())) !=
            static_cast<qint64>(content.size()))
      qFatal("cannot write %s", path.c_str());
    return path;
  }
  // A file of `bytes` NUL bytes that takes no disk space.
  std::string sparse(const char* name, long long bytes) {
    const std::string path = dir_.filePath(name).toStdString();
    if (!make_sparse_file(path, bytes))
      qFatal("cannot create %s", path.c_str());
    return path;
  }
  QTemporaryDir dir_;
};

namespace {

constexpr TextLimits kSmall{100, 10, "a test file"};

// The number (1-based) of the first line longer than max_line, or 0.
long long first_long_line(const std::string& text, std::size_t max_line) {
  long long line = 1;
  std::size_t length = 0;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      length = 0;
    } else if (++length > max_line) {
      return line;
    }
  }
  return 0;
}

}  // namespace

void TestTextFile::reads_a_file_exactly() {
  for (const std::string& content :
       {std::string("a,b\n1,2\n"), std::string("no line break"), std::string("crlf\r\nlines\r\n"),
        std::string(), std::string("nul\0byte\n", 9)}) {
    const std::string path = write("exact.txt", content);
    auto read = read_text_file(path, {100, 20, "a test file"});
    QVERIFY2(read.ok(), read.ok() ? "" : read.error().c_str());
    QCOMPARE(read.value(), content);
  }
  // Across many 64 KiB reads.
  std::string big;
  for (int i = 0; i < 100000; ++i)
    big += std::to_string(i) + "\n";
  auto read = read_text_file(write("big.txt", big), {1 << 20, 16, "a test file"});
  QVERIFY(read.ok());
  QVERIFY(read.value() == big);
}

void TestTextFile::limits_hold_at_the_boundary_byte() {
  const std::string ten(10, 'x');
  QVERIFY(check_text_limits(ten + "\n" + ten, "s", kSmall).ok());
  const Status long_line = check_text_limits(ten + "\n" + ten + "x\n", "s", kSmall);
  QVERIFY(!long_line.ok());
  QCOMPARE(long_line.error(),
           std::string("s:2: line longer than 10 bytes (the limit for a test file)"));
  // The line break is not part of the line; a '\r' before it is.
  QVERIFY(!check_text_limits(ten + "\r\n", "s", kSmall).ok());

  std::string hundred;
  while (hundred.size() < 100)
    hundred += "123456789\n";
  QVERIFY(check_text_limits(hundred, "s", kSmall).ok());
  const Status too_big = check_text_limits(hundred + "1", "s", kSmall);
  QVERIFY(!too_big.ok());
  QCOMPARE(too_big.error(), std::string("s: larger than 100 bytes (the limit for a test file)"));

  const std::string exact_path = write("exact100.txt", hundred);
  QVERIFY(read_text_file(exact_path, kSmall).ok());
  const std::string over_path = write("over100.txt", hundred + "1");
  auto over = read_text_file(over_path, kSmall);
  QVERIFY(!over.ok());
  QCOMPARE(over.error(), over_path + ": larger than 100 bytes (the limit for a test file)");
  const std::string line_path = write("line.txt", "ok\n" + ten + "\n" + ten + "xyz\n");
  auto line = read_text_file(line_path, kSmall);
  QVERIFY(!line.ok());
  QCOMPARE(line.error(), line_path + ":3: line longer than 10 bytes (the limit for a test file)");
}

void TestTextFile::folder_and_missing_file_are_named() {
  auto folder = read_text_file(dir_.path().toStdString(), kSmall);
  QVERIFY(!folder.ok());
  QCOMPARE(folder.error(), dir_.path().toStdString() + ": is a folder, not a test file");
  const std::string missing = dir_.filePath("missing.txt").toStdString();
  auto absent = read_text_file(missing, kSmall);
  QVERIFY(!absent.ok());
  QVERIFY2(absent.error().rfind(missing + ": cannot open for reading", 0) == 0,
           absent.error().c_str());
}

void TestTextFile::dev_zero_is_refused_at_its_first_line_with_bounded_memory() {
  const TextLimits limits{std::size_t{512} << 20, std::size_t{1} << 20, "a BVH file"};
  const bool reset = reset_peak_resident();
  const long long before = reset ? current_resident_bytes() : peak_resident_bytes();
  auto zero = read_text_file("/dev/zero", limits);
  const long long grown = peak_resident_bytes() - before;
  QVERIFY(!zero.ok());
  QCOMPARE(zero.error(),
           std::string("/dev/zero:1: line longer than 1 MiB (the limit for a BVH file)"));
  qInfo("/dev/zero: peak resident memory grew by %lld KiB", grown / 1024);
  QVERIFY2(grown < (8 << 20), qPrintable(QString("grew by %1 bytes").arg(grown)));
}

void TestTextFile::huge_files_are_refused_with_bounded_memory() {
  const TextLimits limits{std::size_t{512} << 20, std::size_t{1} << 20, "a BVH file"};
  // 2 GB: refused from its size, before reading.
  const std::string two_gb = sparse("two_gb.bvh", 2LL << 30);
  bool reset = reset_peak_resident();
  long long before = reset ? current_resident_bytes() : peak_resident_bytes();
  auto huge = read_text_file(two_gb, limits);
  long long grown = peak_resident_bytes() - before;
  QVERIFY(!huge.ok());
  QCOMPARE(huge.error(), two_gb + ": larger than 512 MiB (the limit for a BVH file)");
  QVERIFY2(grown < (1 << 20), qPrintable(QString("grew by %1 bytes").arg(grown)));
  // 100 MB without a line break: refused once the first MiB is read.
  const std::string one_line = sparse("one_line.bvh", 100LL << 20);
  reset = reset_peak_resident();
  before = reset ? current_resident_bytes() : peak_resident_bytes();
  auto line = read_text_file(one_line, limits);
  grown = peak_resident_bytes() - before;
  QVERIFY(!line.ok());
  QCOMPARE(line.error(), one_line + ":1: line longer than 1 MiB (the limit for a BVH file)");
  qInfo("100 MB line: peak resident memory grew by %lld KiB", grown / 1024);
  QVERIFY2(grown < (8 << 20), qPrintable(QString("grew by %1 bytes").arg(grown)));
}

void TestTextFile::pipes_are_read_like_files() {
  const TextLimits limits{1 << 20, 64, "a test file"};
  for (const std::size_t size : {std::size_t{0}, std::size_t{5000}, std::size_t{300000}}) {
    std::string content;
    while (content.size() < size)
      content += "0.1,0.2,0.3," + std::to_string(content.size()) + "\n";
    int fds[2];
    QVERIFY(::pipe(fds) == 0);
    std::thread writer([&] {
      std::size_t done = 0;
      while (done < content.size()) {
        const ssize_t n = ::write(fds[1], content.data() + done, content.size() - done);
        if (n <= 0)
          break;
        done += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
    });
    auto read = read_text_file("/dev/fd/" + std::to_string(fds[0]), limits);
    writer.join();
    ::close(fds[0]);
    QVERIFY2(read.ok(), read.ok() ? "" : read.error().c_str());
    QVERIFY(read.value() == content);
  }
}

void TestTextFile::line_accounting_matches_a_brute_force_reference() {
  std::mt19937_64 random(7);
  for (int round = 0; round < 300; ++round) {
    const std::size_t size = random() % (round % 10 == 0 ? 300000 : 2000);
    const std::size_t max_line = 1 + random() % 200;
    // Line breaks at a random density, so that some texts have long lines and some not.
    const unsigned density = 1 + static_cast<unsigned>(random() % 400);
    std::string text(size, 'a');
    for (char& c : text) {
      if (random() % density == 0)
        c = '\n';
    }
    const long long expected = first_long_line(text, max_line);
    const TextLimits limits{size + 10, max_line, "a test file"};
    const Status in_memory = check_text_limits(text, "t", limits);
    QCOMPARE(in_memory.ok(), expected == 0);
    if (expected != 0) {
      QVERIFY2(in_memory.error().rfind("t:" + std::to_string(expected) + ": line longer", 0) == 0,
               in_memory.error().c_str());
    }
    if (round % 10 == 0) {
      const std::string path = write("random.txt", text);
      auto from_file = read_text_file(path, limits);
      QCOMPARE(from_file.ok(), expected == 0);
      if (expected != 0) {
        QVERIFY(from_file.error().rfind(path + ":" + std::to_string(expected) + ":", 0) == 0);
      } else {
        QVERIFY(from_file.value() == text);
      }
    }
  }
}

void TestTextFile::sizes_read_as_people_write_them() {
  QCOMPARE(describe_bytes(512ull << 20), std::string("512 MiB"));
  QCOMPARE(describe_bytes(4096), std::string("4 KiB"));
  QCOMPARE(describe_bytes(2ull << 30), std::string("2 GiB"));
  QCOMPARE(describe_bytes(1000), std::string("1000 bytes"));
  QCOMPARE(describe_bytes(1536), std::string("1536 bytes"));
}

QTEST_APPLESS_MAIN(TestTextFile)
#include "test_text_file.moc"
