#include "image_dump.h"

#include <cstdio>

#include "egoreach/core/io/atomic_file.h"
#include "png_writer.h"

namespace egoreach::simxr {
namespace {
constexpr std::size_t kMaxQueued = 8;
}

ImageDump::ImageDump(std::string folder) : folder_(std::move(folder)) {
  worker_ = std::thread([this] { run(); });
}

ImageDump::~ImageDump() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void ImageDump::write_png(std::string name, std::vector<std::uint8_t> rgba, std::uint32_t width,
                          std::uint32_t height) {
  push(Job{std::move(name), std::move(rgba), width, height});
}

void ImageDump::write_text(std::string name, std::string text) {
  push(Job{std::move(name), std::vector<std::uint8_t>(text.begin(), text.end()), 0, 0});
}

void ImageDump::push(Job job) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.size() < kMaxQueued; });
  jobs_.push_back(std::move(job));
  changed_.notify_all();
}

void ImageDump::flush() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return jobs_.empty() && !busy_; });
}

void ImageDump::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
    if (jobs_.empty())
      return;  // stopping, everything written
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();
    const std::string path = folder_ + "/" + job.name;
    const Status status =
        job.width > 0 ? write_png_rgba(path, job.bytes, job.width, job.height)
                      : replace_file_atomically(
                            path, std::string_view(reinterpret_cast<const char*>(job.bytes.data()),
                                                   job.bytes.size()));
    if (!status)
      std::fprintf(stderr, "egoreach-simxr: cannot write the eye image: %s\n",
                   status.error().c_str());
    lock.lock();
    busy_ = false;
    changed_.notify_all();
  }
}

}  // namespace egoreach::simxr
