// The solver's one logger: every message to stderr, nothing to stdout.
#pragma once

#include <string_view>

namespace wcbsmpm::log {

/// Suppress info and progress messages (errors still print).
void set_quiet(bool quiet);
bool quiet();
/// A line of information.
void info(std::string_view message);
/// A warning line.
void warn(std::string_view message);
/// A progress line: rewritten in place on a terminal, one line per call otherwise.
void progress(std::string_view message);
/// End a progress line that was rewritten in place.
void end_progress();

}  // namespace wcbsmpm::log
