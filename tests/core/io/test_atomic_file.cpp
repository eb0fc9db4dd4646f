// The atomic output rules (core/io/atomic_file.h) on real files: a new file 0600 whatever
// the umask, an existing file's mode (and owner, as root) kept, links followed and kept,
// folders, devices, FIFOs and sockets refused with nothing written, names at NAME_MAX and
// paths at PATH_MAX, and no temporary file left after any failure (a write cut short by
// RLIMIT_FSIZE, an abandoned replacement).
#include <QtTest>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <memory>

#include "../support/file_fixtures.h"
#include "egoreach/core/io/atomic_file.h"

using namespace egoreach;
using namespace egoreach::test;
namespace fs = std::filesystem;

class TestAtomicFile : public QObject {
  Q_OBJECT
 private slots:
  void init() { dir_ = std::make_unique<QTemporaryDir>(); }
  void new_file_is_owner_only_whatever_the_umask();
  void existing_file_keeps_its_mode();
  void existing_file_keeps_its_owner_as_root();
  void links_are_followed_and_kept();
  void link_loops_and_folder_names_are_refused();
  void special_files_are_refused_and_untouched();
  void names_at_name_max_and_paths_at_path_max();
  void a_failed_write_leaves_the_old_file_and_no_temporary();
  void an_abandoned_replacement_leaves_nothing();
  void new_folder_is_complete_or_absent();

 private:
  // A fresh folder for each test function.
  std::string path(const std::string& name) const {
    return dir_->filePath(QString::fromStdString(name)).toStdString();
  }
  // Every entry of a folder (hidden ones included), sorted; the test's folder by default.
  std::vector<std::string> entries(const std::string& folder = {}) const {
    return folder_entries(folder.empty() ? dir_->path().toStdString() : folder);
  }
  std::unique_ptr<QTemporaryDir> dir_;
};

namespace {

void put(const std::string& file, const std::string& content, mode_t mode) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << content;
  ::chmod(file.c_str(), mode);
}

class UmaskScope {
 public:
  explicit UmaskScope(mode_t mask) : previous_(::umask(mask)) {}
  ~UmaskScope() { ::umask(previous_); }

 private:
  mode_t previous_;
};

}  // namespace

void TestAtomicFile::new_file_is_owner_only_whatever_the_umask() {
  for (const mode_t mask : {mode_t{0}, mode_t{022}, mode_t{077}}) {
    UmaskScope scope(mask);
    const std::string file = path("new" + std::to_string(mask) + ".csv");
    QVERIFY(replace_file_atomically(file, "a,b\n").ok());
    QCOMPARE(file_content(file), std::string("a,b\n"));
    QCOMPARE(mode_of(file) & 07777, mode_t{0600});
  }
  // A caller may ask for another mode for its new files.
  const std::string shared = path("shared.bvh");
  QVERIFY(replace_file_atomically(shared, "x", 0644).ok());
  QCOMPARE(mode_of(shared) & 07777, mode_t{0644});
  QVERIFY(no_temporary_in(entries()));
}

void TestAtomicFile::existing_file_keeps_its_mode() {
  for (const mode_t mode : {mode_t{0600}, mode_t{0640}, mode_t{0644}, mode_t{0755}, mode_t{0444}}) {
    const std::string file = path("kept.json");
    put(file, "old", mode);
    QVERIFY(replace_file_atomically(file, "new content").ok());
    QCOMPARE(file_content(file), std::string("new content"));
    QCOMPARE(mode_of(file) & 07777, mode);
    ::chmod(file.c_str(), 0600);
    fs::remove(file);
  }
  // Set-id bits are not carried to new content.
  const std::string setuid = path("setuid");
  put(setuid, "old", 04755);
  QVERIFY(replace_file_atomically(setuid, "new").ok());
  QCOMPARE(mode_of(setuid) & 07777, mode_t{0755});
}

void TestAtomicFile::existing_file_keeps_its_owner_as_root() {
  if (::geteuid() != 0)
    QSKIP("only root may give a file to another owner: run the tests as root to check it");
  const std::string file = path("owned.csv");
  put(file, "old", 0640);
  QVERIFY(::chown(file.c_str(), 12345, 23456) == 0);
  QVERIFY(replace_file_atomically(file, "new").ok());
  struct stat st {};
  QVERIFY(::stat(file.c_str(), &st) == 0);
  QCOMPARE(st.st_uid, uid_t{12345});
  QCOMPARE(st.st_gid, gid_t{23456});
  QCOMPARE(st.st_mode & 07777, mode_t{0640});
  QCOMPARE(file_content(file), std::string("new"));
}

void TestAtomicFile::links_are_followed_and_kept() {
  fs::create_directory(path("data"));
  const std::string target = path("data/real.bvh");
  put(target, "old", 0640);
  fs::create_symlink("data/real.bvh", path("relative"));  // relative to the link's folder
  fs::create_symlink(target, path("absolute"));
  fs::create_symlink("relative", path("chain"));  // a link to a link
  for (const char* link : {"relative", "absolute", "chain"}) {
    const std::string content = std::string("through ") + link;
    QVERIFY(replace_file_atomically(path(link), content).ok());
    QVERIFY(fs::is_symlink(path(link)));
    QCOMPARE(file_content(target), content);
    QCOMPARE(mode_of(target) & 07777, mode_t{0640});
  }
  QCOMPARE(fs::read_symlink(path("relative")).string(), std::string("data/real.bvh"));
  QCOMPARE(fs::read_symlink(path("chain")).string(), std::string("relative"));
  {
    auto replacement = AtomicReplacement::begin(path("chain"));
    QVERIFY(replacement.ok());
    QCOMPARE(replacement.value().destination(), path("data/real.bvh"));
  }
  // A dangling link: its target is created, the link stays.
  fs::create_symlink("data/new.bvh", path("dangling"));
  QVERIFY(replace_file_atomically(path("dangling"), "created").ok());
  QVERIFY(fs::is_symlink(path("dangling")));
  QCOMPARE(file_content(path("data/new.bvh")), std::string("created"));
  QCOMPARE(mode_of(path("data/new.bvh")) & 07777, mode_t{0600});
  QVERIFY(no_temporary_in(entries()) && no_temporary_in(entries(path("data"))));
}

void TestAtomicFile::link_loops_and_folder_names_are_refused() {
  fs::create_symlink("loop_b", path("loop_a"));
  fs::create_symlink("loop_a", path("loop_b"));
  const Status loop = replace_file_atomically(path("loop_a"), "x");
  QVERIFY(!loop.ok());
  QVERIFY2(loop.error().find("too many levels of symbolic links") != std::string::npos,
           loop.error().c_str());
  QVERIFY2(loop.error().find(path("loop_a")) != std::string::npos, loop.error().c_str());
  QVERIFY(fs::is_symlink(path("loop_a")) && fs::is_symlink(path("loop_b")));
  const Status trailing = replace_file_atomically(path("absent") + "/", "x");
  QVERIFY(!trailing.ok());
  QVERIFY(!fs::exists(path("absent")));
  const Status missing_folder = replace_file_atomically(path("no/such/folder/x.csv"), "x");
  QVERIFY(!missing_folder.ok());
  QVERIFY2(missing_folder.error().find("x.csv") != std::string::npos,
           missing_folder.error().c_str());
  QVERIFY(no_temporary_in(entries()));
}

void TestAtomicFile::special_files_are_refused_and_untouched() {
  // A folder.
  fs::create_directory(path("folder"));
  Status s = replace_file_atomically(path("folder"), "x");
  QVERIFY(!s.ok());
  QCOMPARE(s.error(), "cannot write " + path("folder") +
                          ": it is a folder; only a regular file is replaced, nothing was written");
  QVERIFY(fs::is_directory(path("folder")) && fs::is_empty(path("folder")));
  // A FIFO (never opened: a write would block on it).
  QVERIFY(::mkfifo(path("fifo").c_str(), 0600) == 0);
  s = replace_file_atomically(path("fifo"), "x");
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find("it is a FIFO") != std::string::npos, s.error().c_str());
  QVERIFY(S_ISFIFO(mode_of(path("fifo"))));
  // A socket.
  const std::string socket_path = path("sock");
  const int sock = bind_socket(socket_path);
  QVERIFY(sock >= 0);
  s = replace_file_atomically(socket_path, "x");
  ::close(sock);
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find("it is a socket") != std::string::npos, s.error().c_str());
  QVERIFY(S_ISSOCK(mode_of(socket_path)));
  // A device.
  const std::string device = character_device(path("null"));
  s = replace_file_atomically(device, "x");
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find("it is a device") != std::string::npos, s.error().c_str());
  QVERIFY(S_ISCHR(mode_of(device)));
  // Through a link, the message names both.
  fs::create_symlink(device, path("to_device"));
  s = replace_file_atomically(path("to_device"), "x");
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find(path("to_device") + " (a link to " + device + ")") != std::string::npos,
           s.error().c_str());
  QVERIFY(fs::is_symlink(path("to_device")) && S_ISCHR(mode_of(device)));
  QVERIFY(no_temporary_in(entries()));
}

void TestAtomicFile::names_at_name_max_and_paths_at_path_max() {
  // A name of NAME_MAX bytes: the temporary name stays within NAME_MAX, with room for a
  // writer's "-journal".
  const std::string longest(NAME_MAX, 'n');
  QVERIFY(replace_file_atomically(path(longest), "long name").ok());
  QCOMPARE(file_content(path(longest)), std::string("long name"));
  QVERIFY(replace_file_atomically(path(longest), "again").ok());
  auto replacement = AtomicReplacement::begin(path(longest));
  QVERIFY2(replacement.ok(), replacement.ok() ? "" : replacement.error().c_str());
  const std::string temporary = fs::path(replacement.value().temporary_path()).filename().string();
  QVERIFY(temporary.size() + 16 <= NAME_MAX);
  const int journal = ::open((replacement.value().temporary_path() + "-journal").c_str(),
                             O_WRONLY | O_CREAT | O_EXCL, 0600);
  QVERIFY(journal >= 0);
  ::close(journal);
  fs::remove(replacement.value().temporary_path() + "-journal");
  QVERIFY(replacement.value().write("third").ok() && replacement.value().commit().ok());
  QCOMPARE(file_content(path(longest)), std::string("third"));

  // A destination whose path is PATH_MAX - 1 bytes, with a one-byte name: the temporary
  // file's full path would be longer than PATH_MAX.
  std::string folder = dir_->path().toStdString();
  const std::string component(200, 'd');
  while (folder.size() + 1 + component.size() + 2 < PATH_MAX) {
    folder += "/" + component;
    QVERIFY(::mkdir(folder.c_str(), 0700) == 0);
  }
  std::string last(PATH_MAX - 1 - folder.size() - 1 - 2, 'e');
  if (!last.empty()) {
    folder += "/" + last;
    QVERIFY(::mkdir(folder.c_str(), 0700) == 0);
  }
  const std::string deep = folder + "/x";
  QCOMPARE(deep.size(), std::size_t{PATH_MAX - 1});
  QVERIFY2(replace_file_atomically(deep, "deep").ok(), "a destination at PATH_MAX - 1");
  QCOMPARE(file_content(deep), std::string("deep"));
  QVERIFY(replace_file_atomically(deep, "deeper").ok());
  QCOMPARE(file_content(deep), std::string("deeper"));
  QVERIFY(no_temporary_in(entries(folder)));
  QCOMPARE(entries(folder).size(), std::size_t{1});
}

void TestAtomicFile::a_failed_write_leaves_the_old_file_and_no_temporary() {
  const std::string file = path("old.csv");
  put(file, "the old content", 0640);
  // Writes beyond 1000 bytes fail (EFBIG) for this process, root included.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGXFSZ, &ignore, &previous);
  rlimit old_limit{};
  ::getrlimit(RLIMIT_FSIZE, &old_limit);
  rlimit small = old_limit;
  small.rlim_cur = 1000;
  QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
  const Status s = replace_file_atomically(file, std::string(5000, 'z'));
  const Status folder = write_new_folder_atomically(
      path("export"), {{"a.csv", "small"}, {"b.csv", std::string(5000, 'z')}});
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::sigaction(SIGXFSZ, &previous, nullptr);
  QVERIFY(!s.ok());
  QVERIFY2(s.error().find(file) != std::string::npos, s.error().c_str());
  QCOMPARE(file_content(file), std::string("the old content"));
  QCOMPARE(mode_of(file) & 07777, mode_t{0640});
  QVERIFY(!folder.ok());
  QVERIFY2(folder.error().find("b.csv") != std::string::npos, folder.error().c_str());
  QVERIFY(!fs::exists(path("export")));
  QCOMPARE(entries(), std::vector<std::string>{"old.csv"});
}

void TestAtomicFile::an_abandoned_replacement_leaves_nothing() {
  const std::string file = path("kept.csv");
  put(file, "kept", 0600);
  {
    auto replacement = AtomicReplacement::begin(file);
    QVERIFY(replacement.ok());
    QVERIFY(replacement.value().write("never committed").ok());
    QVERIFY(fs::exists(replacement.value().temporary_path()));
    // Moved, the replacement still owns (and removes) its temporary file once.
    AtomicReplacement moved = std::move(replacement).value();
    QVERIFY(fs::exists(moved.temporary_path()));
  }
  QCOMPARE(file_content(file), std::string("kept"));
  QCOMPARE(entries(), std::vector<std::string>{"kept.csv"});
}

void TestAtomicFile::new_folder_is_complete_or_absent() {
  UmaskScope scope(022);
  const std::string folder = path("export");
  QVERIFY(write_new_folder_atomically(folder, {{"sessions.csv", "s"}, {"trials.csv", "t"}}).ok());
  QCOMPARE(mode_of(folder) & 07777, mode_t{0700});
  QCOMPARE(file_content(folder + "/sessions.csv"), std::string("s"));
  QCOMPARE(file_content(folder + "/trials.csv"), std::string("t"));
  QCOMPARE(mode_of(folder + "/trials.csv") & 07777, mode_t{0600});
  // Anything already there is refused and left alone: a folder, a file, a dangling link.
  put(path("file"), "mine", 0644);
  fs::create_symlink("nowhere", path("link"));
  for (const std::string& taken : {folder, path("file"), path("link")}) {
    const Status s = write_new_folder_atomically(taken, {{"x.csv", "x"}});
    QVERIFY(!s.ok());
    QVERIFY2(s.error().find("already exists") != std::string::npos, s.error().c_str());
  }
  QCOMPARE(entries(folder), (std::vector<std::string>{"sessions.csv", "trials.csv"}));
  QCOMPARE(file_content(path("file")), std::string("mine"));
  QVERIFY(fs::is_symlink(path("link")));
  // A name at NAME_MAX.
  const std::string longest = path(std::string(NAME_MAX, 'f'));
  QVERIFY(write_new_folder_atomically(longest, {{"a.csv", "a"}}).ok());
  QCOMPARE(file_content(longest + "/a.csv"), std::string("a"));
  QVERIFY(no_temporary_in(entries()));
}

QTEST_APPLESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
