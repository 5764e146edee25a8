// Reading, checking and writing scenes: YAML files, `--set key.path=value` overrides, the
// scene as run, and the reference list of keys. Errors name the file, line, column and key.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "towsim/scene/scene.h"

namespace towsim {

/// A scene that cannot be used: `what()` is one line, "file:line:col: key.path: message"
/// (or "--set key.path: message" for overrides). The parts are kept as fields, so a caller
/// (the Python module's `towsim.SceneError`) can point at the place without parsing the text.
class SceneError : public std::runtime_error {
 public:
  /// `file` is the scene's source name, or "--set" for an override (then there is no line and
  /// column); line and column are 1-based, 0 when unknown; `key` is the dotted key path ("" for
  /// the whole file); `message` what is wrong, without the location.
  SceneError(const std::string& what, std::string file, int line, int column, std::string key,
             std::string message)
      : std::runtime_error(what),
        file_(std::move(file)),
        line_(line),
        column_(column),
        key_(std::move(key)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }      ///< 1-based; 0: no line (an override, a missing file)
  int column() const { return column_; }  ///< 1-based; 0: no column
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  int column_ = 0;
  std::string key_;
  std::string message_;
};

/// One `--set` override: a dotted key path and a YAML value ("waves.height", "1.0").
struct Override {
  std::string path;
  std::string value;
};

/// Parses "key.path=value". Throws SceneError if there is no '=' or the key is empty.
Override ParseOverride(const std::string& text);

/// Loads a scene from YAML text; `source_name` is used in messages. Every key is checked for
/// type, range and spelling (unknown keys are rejected with the nearest known key suggested);
/// overrides are applied on top of the file and checked like it. Throws SceneError.
SceneDef LoadSceneFromString(const std::string& yaml, const std::string& source_name,
                             const std::vector<Override>& overrides = {});

/// Loads a scene file. Throws SceneError (also when the file cannot be read).
SceneDef LoadSceneFile(const std::string& path, const std::vector<Override>& overrides = {});

/// The scene as YAML with every key present (defaults applied); loading it gives the same scene.
std::string SceneToYaml(const SceneDef& scene);

/// A Markdown table of every scene key: path, unit, default and meaning.
std::string SceneKeysMarkdown();

}  // namespace towsim
