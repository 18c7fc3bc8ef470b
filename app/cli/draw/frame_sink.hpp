#pragma once
// The frames of `kneering-cli animate` encoded on a worker thread while the
// next frame renders (docs/RENDERING.md "Animations"): PNG files or one
// Ogg/Theora video. At most two frames wait; an encoding error is rethrown
// by push or finish.
#include <vtkSmartPointer.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

class vtkImageData;

namespace kneering::cli {

class FrameSink {
 public:
  // PNG files: path_of(i) is frame i's file; RGBA frames are written as
  // RGB unless alpha.
  static std::unique_ptr<FrameSink> pngs(std::function<std::string(int)> path_of, bool alpha = false);
  // One Theora video at fps (frames must have even sizes; RGBA is read as RGB).
  static std::unique_ptr<FrameSink> video(const std::string& path, int fps);
  ~FrameSink();
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;

  // Queues frame i (the sink owns the image); blocks while two are waiting.
  void push(vtkSmartPointer<vtkImageData> image, int i);
  // Encodes what is queued, closes the video; rethrows an encoding error.
  void finish();

 private:
  using Encode = std::function<void(vtkImageData*, int)>;
  FrameSink(Encode encode, std::function<void()> close);
  void run();

  Encode encode_;
  std::function<void()> close_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<vtkSmartPointer<vtkImageData>, int>> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace kneering::cli
