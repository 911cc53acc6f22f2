#include "render/video_recorder.h"

#include <fmt/format.h>
#include <fmt/std.h>

#include <stdexcept>
#include <utility>

#include "media_io/image_file.h"

namespace testbed::render {
namespace {

// H.264 in MP4 plays everywhere (browsers, CI artefact viewers).
constexpr char kFourcc[4] = {'a', 'v', 'c', '1'};

void check_camera_name(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos) {
    throw std::runtime_error(
        fmt::format("VideoRecorder: camera name \"{}\" cannot be used as a file name", name));
  }
}

}  // namespace

VideoRecorder::VideoRecorder(std::filesystem::path out_dir,
                             const std::vector<std::string>& camera_names, double fps, int width,
                             int height, bool write_png_frames)
    : out_dir_(std::move(out_dir)),
      width_(width),
      height_(height),
      write_png_frames_(write_png_frames) {
  if (camera_names.empty()) {
    throw std::runtime_error("VideoRecorder: no camera names given");
  }
  if (!(fps > 0.0)) {
    throw std::runtime_error(fmt::format("VideoRecorder: fps must be positive, got {}", fps));
  }
  // libx264 encodes 4:2:0 chroma, which needs even dimensions; fail here rather than inside
  // FFmpeg with an obscure message.
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::runtime_error(fmt::format(
        "VideoRecorder: frame size must be positive and even for H.264, got {}x{}", width, height));
  }
  std::filesystem::create_directories(out_dir_);
  for (const std::string& camera : camera_names) {
    check_camera_name(camera);
    if (streams_.contains(camera)) {
      throw std::runtime_error(fmt::format("VideoRecorder: camera \"{}\" listed twice", camera));
    }
    if (write_png_frames_) {
      std::filesystem::create_directories(frames_dir(camera));
    }
    Stream& s = streams_[camera];
    const std::filesystem::path path = video_path(camera);
    // FFmpeg (media_io asks for it explicitly) is the backend whose avc1/MP4 output was verified;
    // the default order could pick GStreamer with a different codec mapping.
    if (!s.writer.open(path, std::string_view(kFourcc, 4), fps, cv::Size(width, height))) {
      streams_.clear();
      throw std::runtime_error(
          fmt::format("VideoRecorder: cv::VideoWriter could not open {} (backend FFmpeg, fourcc "
                      "'{}', {}x{} @ {} fps)",
                      path, std::string_view(kFourcc, 4), width, height, fps));
    }
  }
  open_ = true;
}

VideoRecorder::~VideoRecorder() {
  try {
    close();
  } catch (...) {
    // Destructors must not throw; close() only releases writers.
  }
}

void VideoRecorder::close() {
  for (auto& [camera, s] : streams_) {
    s.writer.release();  // writes the MP4 index (moov atom); without it the file is unplayable
  }
  open_ = false;
}

void VideoRecorder::throw_unknown_camera(const std::string& camera) const {
  std::string known;
  for (const auto& [name, s] : streams_) {
    known += known.empty() ? name : ", " + name;
  }
  throw std::runtime_error(
      fmt::format("VideoRecorder: unknown camera \"{}\"; recording [{}]", camera, known));
}

void VideoRecorder::add_frame(const std::string& camera, const cv::Mat& bgr) {
  if (!open_) {
    throw std::runtime_error(fmt::format("VideoRecorder: add_frame(\"{}\") after close()", camera));
  }
  const auto it = streams_.find(camera);
  if (it == streams_.end()) {
    throw_unknown_camera(camera);
  }
  Stream& s = it->second;
  if (bgr.type() != CV_8UC3 || bgr.cols != width_ || bgr.rows != height_) {
    throw std::runtime_error(fmt::format(
        "VideoRecorder: camera \"{}\" frame must be {}x{} CV_8UC3 (BGR), got {}x{} type {}", camera,
        width_, height_, bgr.cols, bgr.rows, bgr.type()));
  }
  s.writer.write(bgr);
  if (write_png_frames_) {
    const std::filesystem::path png =
        frames_dir(camera) / fmt::format("frame_{:06d}.png", s.frames);
    if (!media_io::write_image(png, bgr)) {
      throw std::runtime_error(fmt::format("VideoRecorder: could not write {}", png));
    }
  }
  ++s.frames;
}

int VideoRecorder::frames_written(const std::string& camera) const {
  const auto it = streams_.find(camera);
  if (it == streams_.end()) {
    throw_unknown_camera(camera);
  }
  return it->second.frames;
}

std::filesystem::path VideoRecorder::video_path(const std::string& camera) const {
  return out_dir_ / (camera + ".mp4");
}

std::filesystem::path VideoRecorder::frames_dir(const std::string& camera) const {
  return out_dir_ / "frames" / camera;
}

}  // namespace testbed::render
