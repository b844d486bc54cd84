// Argument parsing for one `toporoot <command>`: positionals, --options, flags.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace toporootcli
{

/// A mistake in how the program was called (exit code 2, usage printed).
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A problem with the input or the run itself (exit code 1).
class RunError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

class CommandLine
{
public:
  CommandLine(std::string command, std::string summary);

  void addPositional(const std::string& name, const std::string& help, bool required = true);
  /// --name VALUE (or --name=VALUE). An empty default means "unset".
  void addOption(const std::string& name, const std::string& valueName, const std::string& help,
    const std::string& defaultValue = "");
  void addFlag(const std::string& name, const std::string& help);
  /// --name A B C: the words after it, up to the next one starting with '-'
  /// (read back with list()).
  void addList(const std::string& name, const std::string& valueName, const std::string& help);
  /// -x for the option --name (as "-x VALUE").
  void addShortName(char letter, const std::string& name);

  // Arguments most commands share.
  /// <input>: a slice directory, wildcard pattern or 3D image file.
  void addImageInput();
  /// --connectivity 26|6 (read back with connectivity()).
  void addConnectivity();
  int connectivity() const;
  /// --format table|csv|json and --no-progress (read back with format(), progress()).
  void addSummaryOptions();
  std::string format() const;
  bool progress() const;

  /// Parses the arguments after the command name. Throws UsageError.
  void parse(const std::vector<std::string>& args);
  /// parse(), then prints the usage on stdout if --help was given; returns
  /// true in that case (the command is done).
  bool parseOrHelp(const std::vector<std::string>& args);

  bool helpRequested() const { return this->Help; }
  std::string usage() const;

  bool has(const std::string& name) const;
  /// Whether option --name is declared and takes a value (not a flag).
  bool takesValue(const std::string& name) const;
  std::string text(const std::string& name) const;
  /// The words of a list option (empty when not given).
  std::vector<std::string> list(const std::string& name) const;
  double number(const std::string& name) const;
  /// Numbers separated by commas ("0.3,0.1,-1"), each strict; `count` of them
  /// unless it is 0 (any number, at least one). UsageError naming `form`
  /// ("x,y,z") otherwise.
  std::vector<double> numbers(const std::string& name, size_t count, const std::string& form) const;
  /// A duration: a number of at least 0, or inf.
  double seconds(const std::string& name) const;
  /// A finite length above 0, or `absent` when the option is not given.
  double positiveLength(const std::string& name, double absent) const;
  int integer(const std::string& name) const;
  /// The options given (not the positionals), but those named in `except`,
  /// as words to pass on to another command: "--name=value" or "--flag", by name.
  std::vector<std::string> givenOptions(const std::vector<std::string>& except) const;
  /// One of `allowed` (for enumerated options).
  std::string choice(const std::string& name, const std::vector<std::string>& allowed) const;

private:
  struct Argument
  {
    std::string name;
    std::string valueName;
    std::string help;
    std::string defaultValue;
    bool flag = false;
    bool list = false;
    bool positional = false;
    bool required = false;
  };
  const Argument& find(const std::string& name) const;

  std::string Command;
  std::string Summary;
  std::vector<Argument> Arguments;
  std::map<std::string, std::string> Values;
  std::map<std::string, std::vector<std::string>> Lists;
  std::map<std::string, std::string> ShortNames; // "-x" -> "name"
  bool Help = false;
};

} // namespace toporootcli
