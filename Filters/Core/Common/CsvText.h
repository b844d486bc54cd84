// CSV text as RFC 4180 has it: the one writer and reader of every table the
// program writes and reads back (batch tables, trait tables, printed tables).
#pragma once

#include <string>
#include <vector>

namespace toporoot
{

/// One line of cells, ended by "\n": a cell holding a comma, a quote, a
/// carriage return or a newline is quoted, its quotes doubled.
std::string csvLine(const std::vector<std::string>& cells);

/// The records of CSV text: cells split at commas outside quotes, records at
/// line breaks outside quotes ("\r\n" or "\n"); blank lines are no records.
/// `unterminated` tells whether the text ends inside a quoted cell.
std::vector<std::vector<std::string>> parseCsv(const std::string& text, bool& unterminated);

} // namespace toporoot
