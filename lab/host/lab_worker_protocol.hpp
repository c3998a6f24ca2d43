#pragma once
// What the viewer and its lab worker (lab/worker/main.cpp) say on their pipes:
// frames of a 32-bit length (native order) then that many bytes, the first a kind.
//   viewer -> worker: 'S' SceneRequest      'P' PoseRequest      (lab_pipeline.hpp)
//                     'M' ModelSceneRequest (write_model_request), answered as 'S'
//                     'V' max_joints (int32) path text          (skinning.vert to try)
//   worker -> viewer: 'S' states scene      'P' states pose      'E' message
//                     'V' ok (bool) message  (the shader's first error, or why it was refused)
// One answer for each request, in order.
#include <string>
#include <string_view>

namespace skinlab::lab_host {

inline constexpr char kSceneRequest = 'S', kModelSceneRequest = 'M', kPoseRequest = 'P', kShaderRequest = 'V',
                      kErrorAnswer = 'E';

// All of `bytes` to `fd` (blocking, through EINTR); false when it cannot be written.
bool write_all(int fd, std::string_view bytes);

// Blocking, for the worker: false at the end of the input (or on an error).
bool read_frame(int fd, std::string& payload);
bool write_frame(int fd, std::string_view payload);

// Frames out of bytes as they arrive (the viewer reads without blocking).
class FrameAssembler {
 public:
  void take(const char* data, std::size_t n) { buffer_.append(data, n); }
  // The next whole frame's payload, or false when none is complete yet.
  bool next(std::string& payload);

 private:
  std::string buffer_;
};

}  // namespace skinlab::lab_host
