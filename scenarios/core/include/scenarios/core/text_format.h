// Locale-independent number formatting and XML escaping for every output the testbed writes (a result must
// not change with the LC_NUMERIC of whoever runs it), and the atomic whole-file write that every writer uses.
#pragma once

#include <string>

namespace scenarios {

// Fixed-point with `decimals` decimals; "nan" / "inf" / "-inf" for non-finite values.
std::string FormatFixed(double v, int decimals);
// Shortest of %g style with at most `digits` significant digits: 0.3 -> "0.3", 0.0421 -> "0.0421".
std::string FormatSignificant(double v, int digits);

// Escapes text for XML / HTML content and attribute values (& < > " ' and line breaks), replaces control
// characters and invalid UTF-8 that XML 1.0 cannot carry by '?'.
std::string EscapeXml(const std::string& text);

// An argument as a POSIX shell takes it back: itself when it is only [A-Za-z0-9_./=:,+-], else single-quoted. For
// the commands the testbed records (summary.json's command, a sweep point's rerun command).
std::string ShellQuote(const std::string& arg);

// Writes `path + ".tmp"` and renames it into place, so a failure never leaves a half-written file under
// `path`. Throws std::runtime_error naming the path when it cannot be written.
void WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace scenarios
