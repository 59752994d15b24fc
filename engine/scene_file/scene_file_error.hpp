#pragma once
// One error in a scene file, as one line: FILE:LINE:COLUMN: JSON.PATH: what is wrong.
#include "scene_file/one_line.hpp"

#include <stdexcept>
#include <string>

namespace motorka::scenefile {

class SceneFileError : public std::runtime_error {
 public:
  SceneFileError(std::string inFile, int atLine, int atColumn, std::string jsonPath, std::string what)
      : std::runtime_error(format(inFile, atLine, atColumn, jsonPath, what)),
        file(std::move(inFile)), line(atLine), column(atColumn), path(std::move(jsonPath)), message(std::move(what)) {}

  std::string file;
  int line, column;
  std::string path;  // e.g. objects[2].transform.axis; empty: the whole file
  std::string message;

 private:
  static std::string format(const std::string& file, int line, int column, const std::string& path,
                            const std::string& message) {
    // line 0: the file as a whole (it cannot be read).
    std::string where = line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " : file + ": ";
    return oneLine(where + (path.empty() ? "" : path + ": ") + message);
  }
};

}  // namespace motorka::scenefile
