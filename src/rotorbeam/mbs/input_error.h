#pragma once
// Bad user input: thrown by the case reader and the model builder, mapped to exit code 2.

#include <stdexcept>
#include <utility>
#include <string>

namespace rotorbeam {

/// An error in a case file. `key_path` names the offending key (`blade.sections[3].GJ`),
/// `line`/`column` are 1-based positions where the YAML parser knows them (0 = unknown).
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key_path, std::string what_expected, int line = 0,
             int column = 0)
      : std::runtime_error(Format(file, key_path, what_expected, line, column)),
        file_(std::move(file)),
        key_path_(std::move(key_path)),
        what_expected_(std::move(what_expected)),
        line_(line),
        column_(column) {}

  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& what_expected() const { return what_expected_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  static std::string Format(const std::string& file, const std::string& key_path,
                            const std::string& what_expected, int line, int column) {
    std::string out;
    out.append(file.empty() ? "<case>" : file);
    if (line > 0) out.append(":").append(std::to_string(line));
    if (line > 0 && column > 0) out.append(":").append(std::to_string(column));
    out.append(": ").append(key_path.empty() ? "(document)" : key_path);
    out.append(": ").append(what_expected);
    return out;
  }

  std::string file_;
  std::string key_path_;
  std::string what_expected_;
  int line_;
  int column_;
};

}  // namespace rotorbeam
