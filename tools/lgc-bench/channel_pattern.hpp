#pragma once
// A channel pattern of the log's `event_channels` (a std::regex matched against channel names),
// judged at load so that a bad one is refused with its key before anything is written.
//
// std::regex compiles and matches by recursion, one stack frame per pattern element or
// repetition: a pattern of about 100k characters overflows the stack (SIGSEGV), and so does a
// short one that repeats by count (`(.{1000}){1000}` is a million states). So a pattern is at
// most kMaxChannelPatternLength characters and has no `{n}` counts; what remains (`.*`, `|`,
// `[...]`, `?`, `+`, groups) keeps the automaton within a few states per character.
#include <cstddef>
#include <regex>
#include <string>

namespace bench {

// LCM channel names are at most 63 characters; a pattern four times that covers any listing.
inline constexpr std::size_t kMaxChannelPatternLength = 256;

// Why `pattern` is refused, or empty if it is a valid channel pattern.
inline std::string channel_pattern_problem(const std::string& pattern) {
  if (pattern.empty()) return "is empty (it would match no channel)";
  if (pattern.size() > kMaxChannelPatternLength)
    return "is " + std::to_string(pattern.size()) + " characters long; at most " +
           std::to_string(kMaxChannelPatternLength);
  if (pattern.find('{') != std::string::npos) return "'" + pattern + "' uses a {n} count: not allowed in channel patterns";
  try {
    std::regex re(pattern);
  } catch (const std::regex_error& e) {
    return "'" + pattern + "' is not a valid regular expression (" + e.what() + ")";
  }
  return {};
}

}  // namespace bench
