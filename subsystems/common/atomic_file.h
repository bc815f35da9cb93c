#pragma once
/// Files never half-written (interfaces.md): the text goes to a temporary
/// name beside the target, unique to this process and call, and is renamed
/// over the target once complete, so that a reader sees the old file or the
/// new one, never a part of it, and concurrent writers never share a
/// temporary. The one writer of every layer's output files (run folders,
/// model files, VTK frames).
#include <string>

namespace catapult {

/// Writes text to path atomically. Throws std::runtime_error naming the file
/// ("cannot write …", "cannot rename … to …: why") and leaves no temporary
/// behind when it fails; the target is then unchanged.
void writeFileAtomic(const std::string& path, const std::string& text);

}  // namespace catapult
