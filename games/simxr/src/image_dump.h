#pragma once
// The eye images the runtime dumps (EGOREACH_SIMXR_DUMP): read back in the application's GL
// context at xrEndFrame (the only GL work on the frame's thread), then encoded and written
// by one worker thread, so the frame loop does not wait on zlib or the disk unless the
// worker falls 8 images behind. Each image is `frame-<n>-view-<v>.png`, with
// `frame-<n>.json` beside it: the display time and, for each view, the pose (in the layer's
// space) and field of view the application submitted, so a test can project world points
// into the image. The destructor writes what is queued and joins the thread.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace egoreach::simxr {

class ImageDump {
 public:
  explicit ImageDump(std::string folder);
  ~ImageDump();
  ImageDump(const ImageDump&) = delete;
  ImageDump& operator=(const ImageDump&) = delete;

  const std::string& folder() const { return folder_; }
  // Queues an image (rows top to bottom, RGBA8) to be written as `name` in the folder.
  void write_png(std::string name, std::vector<std::uint8_t> rgba, std::uint32_t width,
                 std::uint32_t height);
  // Queues a text file.
  void write_text(std::string name, std::string text);
  // Every queued file written.
  void flush();

 private:
  struct Job {
    std::string name;
    std::vector<std::uint8_t> bytes;      // RGBA pixels, or the text
    std::uint32_t width = 0, height = 0;  // 0: text
  };
  void push(Job job);
  void run();

  std::string folder_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> jobs_;
  bool busy_ = false;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace egoreach::simxr
