// Frame lists ("12", "1-24", "1-24x2", "1,5,10-12") and output path patterns ("####", "$F4").
#pragma once
#include <string>
#include <vector>

namespace tsun {

// Parses a frame list; frames come back in the order given, duplicates dropped.
// Throws InputError (without location: the caller adds it) on a malformed or reversed range.
std::vector<int> parse_frames(const std::string& text);

// True when the pattern holds a frame token (a run of '#' or $F / $Fn).
bool has_frame_token(const std::string& pattern);

// Replaces every run of N '#' with the frame padded to N digits, and $Fn with the frame padded to
// n digits ($F alone: no padding). Negative frames keep their sign before the padding. Throws
// InputError if a token pads to more than 32 digits ($F2000000000).
std::string expand_frame_pattern(const std::string& pattern, int frame);

}  // namespace tsun
