#pragma once
// Which files a file may name. A scene file, a glTF, an OBJ and its MTL name other files (meshes,
// textures, included models, buffers, images, material libraries); motorka renders files that
// others wrote and publishes what it draws, so a named file must lie inside the folder of the file
// that names it, the working directory, or a folder the user allowed (--allow-path,
// MOTORKA_ALLOW_PATHS), after every symbolic link is followed; and it must be a regular file.
// The files given on the command line are the user's own choice and are not checked here.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace motorka {

// Why a named path is refused, in words that follow the key that named it:
// "'../x.png' is outside the folders motorka may read (...)", "'fifo.png' is a FIFO, not a file".
class InputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Adds a folder (process-wide; set before loading). Throws InputPathError when it is no folder.
void allowInputFolder(const std::filesystem::path& folder);
// Each folder of a colon-separated list, as allowInputFolder (MOTORKA_ALLOW_PATHS).
void allowInputFolders(const std::string& colonSeparated);
void clearAllowedInputFolders();
std::vector<std::filesystem::path> allowedInputFolders();

// The file that `name` (relative to `namingFolder`, or absolute) names, as a file in `namingFolder`
// names it: returns the path to open (namingFolder / name). Throws InputPathError when it does not
// exist, lies outside namingFolder, the working directory and every allowed folder once links are
// followed, or is not a regular file.
std::filesystem::path resolveNamedInput(const std::string& name, const std::filesystem::path& namingFolder);

// A file that `name` names for motorka to write (check's goldens): as resolveNamedInput where it
// exists; where it does not, the place it would be must lie in the same folders.
std::filesystem::path resolveNamedOutput(const std::string& name, const std::filesystem::path& namingFolder);

// What a path that exists is when it is not a regular file ("a folder", "a FIFO", "a character
// device", "a block device", "a socket"); empty for a regular file or one that does not exist.
std::string nonRegularKind(const std::filesystem::path& path);

}  // namespace motorka
