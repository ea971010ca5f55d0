// ffmpeg for bout --video, run without a shell: found on PATH here, spawned with an argument vector.
#pragma once

#include <optional>
#include <string>

#include "ringside/core/error.hpp"

namespace ringside::cli {

// The first executable regular file named `program` in $PATH's folders (an empty entry is the
// current folder, as for execvp), made absolute; or nothing.
std::optional<std::string> find_on_path(const std::string& program);

// Encodes frames_dir/frame_00000.png, frame_00001.png, ... (30 fps, H.264) into `mp4`, an existing
// (empty) file that is replaced. ffmpeg runs in `frames_dir` and reads the frames by a relative
// pattern, so no character of the folder's name ('%', ':', a quote) reaches its parser; the output
// is named "file:ABSOLUTE" so that no protocol prefix is read into it. stdin is /dev/null; what
// ffmpeg says on stderr becomes the error message. `target` is the name the error reports.
Status encode_mp4(const std::string& ffmpeg, const std::string& frames_dir, const std::string& mp4, const std::string& target);

}  // namespace ringside::cli
