#pragma once
// Writing output files so that a destination is always either what it was or the whole
// new content. Every command's output goes through these functions; their rules:
//  - the content goes to a temporary file in the destination's folder, is flushed to
//    disk, then renamed over the destination (and the folder flushed);
//  - a symbolic link is followed to its final target, which is replaced: the link stays;
//  - a folder, a device, a FIFO or a socket is refused with an error naming the path,
//    before anything is written;
//  - an existing file keeps its permission bits (rwx for user, group and others; set-id
//    and sticky bits are dropped) and, where the process may set them, its owner and
//    group; a new file gets `new_file_mode`, by default kPatientDataFileMode (0600, not
//    subject to the umask): exports, backups and motion files hold patient data;
//  - the temporary file is named ".<start of the name>.<random>.tmp" within the folder's
//    NAME_MAX, leaving 16 bytes for suffixes such as SQLite's "-journal", whatever the
//    destination's name; files are opened relative to their folder, so a destination
//    whose path is near PATH_MAX works too;
//  - on any failure the temporary file is removed and the destination is untouched.
// POSIX (Linux, macOS). Not kept: ACLs, extended attributes, other hard links to the
// destination (they keep the old content).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "egoreach/core/result.h"

namespace egoreach {

inline constexpr unsigned kPatientDataFileMode = 0600;
inline constexpr unsigned kPatientDataFolderMode = 0700;

// One replacement in progress: begin() checks the destination and creates the empty
// temporary file, write() appends to it (or a writer that needs a path, such as SQLite,
// fills temporary_path()), commit() puts it in place. Destroyed uncommitted, it removes
// the temporary file.
class AtomicReplacement {
 public:
  static Result<AtomicReplacement> begin(const std::string& path,
                                         unsigned new_file_mode = kPatientDataFileMode);
  AtomicReplacement(AtomicReplacement&& other) noexcept;
  AtomicReplacement& operator=(AtomicReplacement&& other) noexcept;
  AtomicReplacement(const AtomicReplacement&) = delete;
  AtomicReplacement& operator=(const AtomicReplacement&) = delete;
  ~AtomicReplacement();

  // The file that will be replaced: `path`, or the final target of the link it names.
  const std::string& destination() const { return destination_; }
  const std::string& temporary_path() const { return temporary_path_; }

  Status write(std::string_view data);
  // Flushes the content, sets the mode (and owner), renames, flushes the folder. After a
  // failure the temporary file is gone and the destination unchanged.
  Status commit();

 private:
  AtomicReplacement() = default;
  void discard();

  std::string destination_;     // as given or resolved, for messages
  std::string name_;            // the destination's name in its folder
  std::string temporary_name_;  // the temporary file's name in the same folder
  std::string temporary_path_;
  int folder_fd_ = -1;
  int fd_ = -1;
  unsigned mode_ = kPatientDataFileMode;
  bool keep_owner_ = false;
  unsigned owner_ = 0, group_ = 0;
};

// The whole of `content` into `path` through an AtomicReplacement.
Status replace_file_atomically(const std::string& path, std::string_view content,
                               unsigned new_file_mode = kPatientDataFileMode);

// A new folder `folder` holding `files` (name, content; names without '/'), created as a
// temporary folder beside it and renamed into place: a reader sees no folder or the
// complete one. `folder` must not exist, as anything (a link, even dangling, included).
// The folder gets kPatientDataFolderMode, the files kPatientDataFileMode.
Status write_new_folder_atomically(const std::string& folder,
                                   const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace egoreach
