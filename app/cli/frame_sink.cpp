// FrameSink (frame_sink.hpp).
#include "frame_sink.hpp"

#include <vtkImageData.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPNGWriter.h>

#include <memory>
#include <stdexcept>

namespace kneering::cli {

std::unique_ptr<FrameSink> FrameSink::pngs(std::function<std::string(int)> path_of) {
  return std::unique_ptr<FrameSink>(new FrameSink(
      [path_of = std::move(path_of)](vtkImageData* im, int i) {
        auto w = vtkSmartPointer<vtkPNGWriter>::New();
        w->SetInputData(im);
        const std::string path = path_of(i);
        w->SetFileName(path.c_str());
        w->Write();
        if (w->GetErrorCode() != 0) throw std::runtime_error("could not write frame " + path);
      },
      [] {}));
}

std::unique_ptr<FrameSink> FrameSink::video(const std::string& path, int fps) {
  auto writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetRate(fps);
  writer->SetQuality(2);
  auto started = std::make_shared<bool>(false);
  return std::unique_ptr<FrameSink>(new FrameSink(
      [writer, started](vtkImageData* im, int) {
        writer->SetInputData(im);
        if (!*started) writer->Start(), *started = true;
        writer->Write();
        if (writer->GetError()) throw std::runtime_error("the Ogg/Theora writer failed");
      },
      [writer, started] {
        if (*started) writer->End();
        if (writer->GetError()) throw std::runtime_error("the Ogg/Theora writer failed");
      }));
}

FrameSink::FrameSink(Encode encode, std::function<void()> close)
    : encode_(std::move(encode)), close_(std::move(close)), worker_([this] { run(); }) {}

FrameSink::~FrameSink() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FrameSink::run() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return done_ || !queue_.empty(); });
    if (queue_.empty()) return;
    auto job = std::move(queue_.front());
    lock.unlock();
    try {
      if (!error_) encode_(job.first, job.second);
    } catch (...) {
      lock.lock();
      error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    queue_.pop_front();  // after encoding: push() waits for room, finish() for an empty queue
    lock.unlock();
    cv_.notify_all();
  }
}

void FrameSink::push(vtkSmartPointer<vtkImageData> image, int i) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return queue_.size() < 2 || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.emplace_back(std::move(image), i);
  lock.unlock();
  cv_.notify_all();
}

void FrameSink::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return queue_.empty(); });
    done_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  if (error_) std::rethrow_exception(error_);
  close_();
}

}  // namespace kneering::cli
