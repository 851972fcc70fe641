// SPDX-License-Identifier: MIT
// Atomic file replacement: the target path always holds either the complete old file or the
// complete new one, never a partial write, even if the process crashes or an exception is thrown.
//
// Protocol (POSIX): create a uniquely named temporary file in the target's directory (mkstemp),
// let the caller fill it, fsync it, rename() it over the target (atomic on one file system), and
// fsync the directory so the rename itself is durable. On any failure the temporary file is removed
// and the exception propagates; the old target is untouched. A hard crash can leave a stray
// temporary named ".<target name>.tmp<random>" in the directory, never a torn target.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace mpsfsi {

/// Replace `target` atomically with the file that `writer(temp_path)` creates at `temp_path`.
/// For libraries that open files by name (VTK, HDF5): the temporary already exists (empty) when
/// `writer` is called and may be truncated or overwritten by it. `writer` reports failure by
/// throwing. The target's directory must exist. Throws std::runtime_error naming the path on any
/// system-call failure.
void write_file_atomically(const std::filesystem::path& target,
                           const std::function<void(const std::filesystem::path& temp_path)>& writer);

/// Replace `target` atomically with exactly the bytes of `contents`.
void write_file_atomically(const std::filesystem::path& target, std::string_view contents);

}  // namespace mpsfsi
