#pragma once
// Output files are written to a temporary name and renamed when complete (docs/cli.md:
// never a half-written output file).

#include <fstream>
#include <string>

namespace rotorbeam {

/// Writes `content` to `path` atomically; "-" writes to stdout. Throws std::runtime_error
/// when the file cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// A file written piece by piece (a long time series) under a temporary name and renamed to
/// `path` by Commit(); without Commit() the temporary file is removed.
class AtomicFileStream {
 public:
  explicit AtomicFileStream(std::string path);
  ~AtomicFileStream();
  AtomicFileStream(const AtomicFileStream&) = delete;
  AtomicFileStream& operator=(const AtomicFileStream&) = delete;

  void Write(const std::string& text);
  /// The stream of the temporary file, for writers that take a std::ostream; Commit() reports
  /// its errors.
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames; throws std::runtime_error when that fails.
  void Commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace rotorbeam
