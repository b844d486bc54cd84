// Fuzz targets of the command line: runs `toporoot <words>` in this process,
// as main() does, with its stdout and stderr captured, and traps on what a
// user must never see: an exit status other than 0, 1 or 2, a failure
// without an error sentence or with more than that one line, a C++ library's own text (std::bad_alloc,
// basic_string::substr; unless the input holds it, as messages quote the
// input), raw control bytes of the input, or anything a C library prints
// to the terminal itself.
#pragma once

#include "Commands.h"
#include "Pipeline.h"

#include "FuzzFile.h"

#include <algorithm>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <fcntl.h>
#include <unistd.h>

struct FuzzCommandResult
{
  int status = 0;
  std::string out, err;
};

inline FuzzCommandResult fuzzCommandLine(const toporootcli::Arguments& words, const uint8_t* input, size_t size)
{
  static const bool captured = [] {
    toporootcli::installMessageCapture();
    return true;
  }();
  (void)captured;
  std::ostringstream out, err;
  std::streambuf* oldOut = std::cout.rdbuf(out.rdbuf());
  std::streambuf* oldErr = std::cerr.rdbuf(err.rdbuf());
  // What C libraries print straight to the terminal (fprintf to stderr: the
  // NIfTI library, MetaIO) goes to a file, which must stay empty.
  static const std::string printed = fuzzFolder() + "/printed.txt";
  std::fflush(stderr);
  const int savedStderr = ::dup(2);
  const int sink = ::open(printed.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(sink, 2);
  FuzzCommandResult r;
  r.status = toporootcli::runCommandLine(words);
  std::fflush(stderr);
  ::dup2(savedStderr, 2);
  ::close(savedStderr);
  ::close(sink);
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  r.out = out.str();
  r.err = err.str();
  std::error_code missing;
  const auto printedBytes = std::filesystem::file_size(printed, missing);
  if (!missing && printedBytes != 0)
    __builtin_trap(); // a library wrote to the terminal beside our one sentence
  if (r.status < 0 || r.status > 2)
    __builtin_trap();
  if (r.status != 0 && r.err.find(": error: ") == std::string::npos)
    __builtin_trap(); // failed without saying why
  if (r.status == 1 && std::count(r.err.begin(), r.err.end(), '\n') != 1)
    __builtin_trap(); // a failure is one sentence, without warnings around it
  const std::string given(reinterpret_cast<const char*>(input), size);
  for (const std::string* text : { &r.out, &r.err })
    for (const char* library : { "std::", "basic_string", "terminate" })
      if (text->find(library) != std::string::npos && given.find(library) == std::string::npos)
        __builtin_trap();
  for (char c : r.err)
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n')
      __builtin_trap();
  return r;
}

/// An empty folder for one run's outputs (made again on every call).
inline std::string fuzzOutputFolder(const std::string& folder)
{
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}
