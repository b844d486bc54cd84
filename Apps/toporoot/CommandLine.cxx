#include "CommandLine.h"

#include <algorithm>

#include "StrictNumbers.h"


#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace toporootcli
{

CommandLine::CommandLine(std::string command, std::string summary)
  : Command(std::move(command))
  , Summary(std::move(summary))
{
}

void CommandLine::addPositional(const std::string& name, const std::string& help, bool required)
{
  Argument a;
  a.name = name;
  a.help = help;
  a.positional = true;
  a.required = required;
  this->Arguments.push_back(a);
}

void CommandLine::addOption(const std::string& name, const std::string& valueName,
  const std::string& help, const std::string& defaultValue)
{
  Argument a;
  a.name = name;
  a.valueName = valueName;
  a.help = help;
  a.defaultValue = defaultValue;
  this->Arguments.push_back(a);
}

void CommandLine::addFlag(const std::string& name, const std::string& help)
{
  Argument a;
  a.name = name;
  a.help = help;
  a.flag = true;
  this->Arguments.push_back(a);
}

void CommandLine::addList(const std::string& name, const std::string& valueName, const std::string& help)
{
  Argument a;
  a.name = name;
  a.valueName = valueName;
  a.help = help;
  a.list = true;
  this->Arguments.push_back(a);
}

void CommandLine::addShortName(char letter, const std::string& name)
{
  this->ShortNames[std::string("-") + letter] = name;
}

void CommandLine::addImageInput()
{
  this->addPositional("input", "directory of PNG/TIFF slices, wildcard pattern, or 3D image file");
}

void CommandLine::addConnectivity()
{
  this->addOption("connectivity", "26|6", "connectivity of the shape (the background takes the other)", "26");
}

int CommandLine::connectivity() const
{
  return std::stoi(this->choice("connectivity", { "26", "6" }));
}

void CommandLine::addSummaryOptions()
{
  this->addOption("format", "table|csv|json", "format of the results on stdout", "table");
  this->addFlag("no-progress", "do not draw a progress bar");
}

std::string CommandLine::format() const
{
  return this->choice("format", { "table", "csv", "json" });
}

bool CommandLine::progress() const
{
  return !this->has("no-progress");
}

const CommandLine::Argument& CommandLine::find(const std::string& name) const
{
  for (const Argument& a : this->Arguments)
    if (a.name == name)
      return a;
  throw std::logic_error("undeclared argument " + name);
}

bool CommandLine::takesValue(const std::string& name) const
{
  for (const Argument& a : this->Arguments)
    if (a.name == name && !a.positional)
      return !a.flag;
  return false;
}

void CommandLine::parse(const std::vector<std::string>& args)
{
  size_t nextPositional = 0;
  std::vector<const Argument*> positionals;
  for (const Argument& a : this->Arguments)
    if (a.positional)
      positionals.push_back(&a);

  for (size_t i = 0; i < args.size(); ++i)
  {
    const auto shortName = this->ShortNames.find(args[i]);
    const std::string& arg = shortName != this->ShortNames.end() ? "--" + shortName->second : args[i];
    if (arg == "-h" || arg == "--help")
    {
      this->Help = true;
      return;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0)
    {
      std::string name = arg.substr(2);
      std::string value;
      bool hasValue = false;
      const size_t eq = name.find('=');
      if (eq != std::string::npos)
      {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        hasValue = true;
      }
      const Argument* option = nullptr;
      for (const Argument& a : this->Arguments)
        if (!a.positional && a.name == name)
          option = &a;
      if (!option)
        throw UsageError("unknown option --" + name + " for '" + this->Command + "'.");
      if (option->list)
      {
        if (hasValue)
          throw UsageError("--" + name + " takes the words after it, not '=" + value + "'.");
        this->Values[name] = "1";
        while (i + 1 < args.size() && args[i + 1].compare(0, 1, "-") != 0)
          this->Lists[name].push_back(args[++i]);
        continue;
      }
      if (option->flag)
      {
        if (hasValue)
          throw UsageError("--" + name + " takes no value.");
        this->Values[name] = "1";
        continue;
      }
      if (!hasValue)
      {
        if (i + 1 >= args.size())
          throw UsageError("--" + name + " needs a value (" + option->valueName + ").");
        value = args[++i];
      }
      this->Values[name] = value;
      continue;
    }
    if (nextPositional >= positionals.size())
      throw UsageError("unexpected argument '" + arg + "' for '" + this->Command + "'.");
    this->Values[positionals[nextPositional++]->name] = arg;
  }
  for (const Argument* p : positionals)
    if (p->required && !this->Values.count(p->name))
      throw UsageError("missing argument <" + p->name + "> for '" + this->Command + "'.");
}

bool CommandLine::parseOrHelp(const std::vector<std::string>& args)
{
  this->parse(args);
  if (this->Help)
    std::cout << this->usage();
  return this->Help;
}

std::string CommandLine::usage() const
{
  std::ostringstream s;
  s << "usage: toporoot " << this->Command;
  for (const Argument& a : this->Arguments)
    if (a.positional)
      s << (a.required ? " <" : " [<") << a.name << (a.required ? ">" : ">]");
  s << " [options]\n\n" << this->Summary << "\n\n";
  for (const Argument& a : this->Arguments)
  {
    std::string head = a.positional ? "<" + a.name + ">"
                                    : "--" + a.name + (a.flag ? "" : " " + a.valueName + (a.list ? " ..." : ""));
    s << "  " << head;
    const size_t width = 26;
    s << (head.size() + 2 < width ? std::string(width - head.size() - 2, ' ') : "\n" + std::string(width, ' '));
    s << a.help;
    if (!a.defaultValue.empty())
      s << " (default " << a.defaultValue << ")";
    s << "\n";
  }
  s << "  -h, --help" << std::string(26 - 12, ' ') << "show this help\n";
  return s.str();
}

bool CommandLine::has(const std::string& name) const
{
  return this->Values.count(name) > 0 || !this->find(name).defaultValue.empty();
}

std::vector<std::string> CommandLine::list(const std::string& name) const
{
  const auto it = this->Lists.find(name);
  return it == this->Lists.end() ? std::vector<std::string>() : it->second;
}

std::string CommandLine::text(const std::string& name) const
{
  const auto it = this->Values.find(name);
  if (it != this->Values.end())
    return it->second;
  const Argument& a = this->find(name);
  if (a.defaultValue.empty())
    throw UsageError("--" + name + " is required for '" + this->Command + "'.");
  return a.defaultValue;
}

double CommandLine::number(const std::string& name) const
{
  const std::string t = this->text(name);
  double v = 0;
  if (!toporoot::parseFiniteDouble(t, v))
    throw UsageError("--" + name + " must be a number, not '" + t + "'.");
  return v;
}

std::vector<std::string> CommandLine::givenOptions(const std::vector<std::string>& except) const
{
  std::vector<std::string> words;
  for (const auto& [name, value] : this->Values)
  {
    const Argument& a = this->find(name);
    if (a.positional || std::find(except.begin(), except.end(), name) != except.end())
      continue;
    words.push_back(a.flag || a.list ? "--" + name : "--" + name + "=" + value);
    for (const std::string& item : this->list(name))
      words.push_back(item);
  }
  return words;
}

std::vector<double> CommandLine::numbers(const std::string& name, size_t count, const std::string& form) const
{
  const std::string t = this->text(name);
  std::vector<double> values;
  size_t start = 0;
  bool ok = true;
  while (ok)
  {
    const size_t comma = t.find(',', start);
    double v = 0;
    ok = toporoot::parseFiniteDouble(t.substr(start, comma == std::string::npos ? std::string::npos : comma - start), v);
    values.push_back(v);
    if (comma == std::string::npos)
      break;
    start = comma + 1;
  }
  if (!ok || (count > 0 && values.size() != count))
    throw UsageError("--" + name + " must be " + form + ", numbers separated by commas, not '" + t + "'.");
  return values;
}

double CommandLine::seconds(const std::string& name) const
{
  const std::string t = this->text(name);
  double v = 0;
  if (!toporoot::parseDouble(t, v) || !(v >= 0))
    throw UsageError("--" + name + " must be a number of seconds, at least 0 (inf: no limit), not '" + t + "'.");
  return v;
}

double CommandLine::positiveLength(const std::string& name, double absent) const
{
  if (!this->has(name))
    return absent;
  const std::string t = this->text(name);
  double v = 0;
  if (!toporoot::parseDouble(t, v) || !(v > 0) || !std::isfinite(v))
    throw UsageError("--" + name + " must be a positive length, not '" + t + "'.");
  return v;
}

int CommandLine::integer(const std::string& name) const
{
  const std::string t = this->text(name);
  int64_t v = 0;
  if (!toporoot::parseInteger(t, v) || v < -2147483647LL || v > 2147483647LL)
    throw UsageError("--" + name + " must be a whole number, not '" + t + "'.");
  return static_cast<int>(v);
}

std::string CommandLine::choice(const std::string& name, const std::vector<std::string>& allowed) const
{
  const std::string t = this->text(name);
  for (const std::string& a : allowed)
    if (a == t)
      return t;
  std::string list;
  for (const std::string& a : allowed)
    list += (list.empty() ? "" : ", ") + a;
  throw UsageError("--" + name + " must be one of " + list + ", not '" + t + "'.");
}

} // namespace toporootcli
