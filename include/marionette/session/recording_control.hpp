// RecordingControl: the posing session's recording (V). While it is on, the window writes a PNG
// per frame to next_frame_path(); this owns the folder and the frame count, not the images.
#pragma once

#include <filesystem>
#include <string>

#include "marionette/session/status_line.hpp"

namespace marionette {

class RecordingControl {
 public:
  // Recording folders tried per start ("<model>-rec-001" ... "-999").
  static constexpr int kMaxRecordingFolders = 999;

  bool recording() const { return recording_; }
  // Makes a new folder "<stem>-rec-NNN" under root() (default: the working directory) and counts
  // frames from 1; failure to make it leaves recording off (the line says why).
  void start(const std::string& stem, StatusLine& line);
  // Stops; the line says how many frames went where.
  void stop(StatusLine& line);
  void set_root(std::filesystem::path root) { root_ = std::move(root); }
  const std::filesystem::path& dir() const { return dir_; }
  int frames() const { return frames_; }
  // The file for the next frame ("frame_000001.png", ...), counted.
  std::filesystem::path next_frame_path();
  // Stops recording with the error a frame's write gave.
  void failed(const std::string& error, StatusLine& line);

 private:
  bool recording_ = false;
  std::filesystem::path root_;
  std::filesystem::path dir_;
  int frames_ = 0;
};

}  // namespace marionette
