#include "tsun/scene/frames.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <set>

#include "tsun/core/error.h"

namespace tsun {
namespace {

// Frames beyond this are almost certainly a typo and would allocate huge lists.
constexpr long kMaxFramesInList = 1000000;
// Wider padding than this is a typo; $F2000000000 would otherwise ask for 2 GB of zeros.
constexpr size_t kMaxPadding = 32;

int parse_int(const std::string& text, const std::string& whole) {
  int value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!text.empty() && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || text.empty())
    throw InputError(fmt::format("bad frame list '{}': '{}' is not a frame number", whole, text));
  return value;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t");
  size_t b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<int> parse_frames(const std::string& text) {
  std::vector<int> frames;
  if (trim(text).empty()) throw InputError("bad frame list: it is empty");
  size_t start = 0;
  while (start <= text.size()) {
    size_t comma = text.find(',', start);
    std::string part =
        trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    start = comma == std::string::npos ? text.size() + 1 : comma + 1;
    if (part.empty()) throw InputError(fmt::format("bad frame list '{}': empty item", text));
    // A '-' after the first character separates a range (the first may be a minus sign).
    size_t dash = part.find('-', 1);
    if (dash == std::string::npos) {
      frames.push_back(parse_int(part, text));
      continue;
    }
    int first = parse_int(trim(part.substr(0, dash)), text);
    std::string rest = part.substr(dash + 1);
    int step = 1;
    size_t x = rest.find('x');
    if (x != std::string::npos) {
      step = parse_int(trim(rest.substr(x + 1)), text);
      rest = rest.substr(0, x);
      if (step < 1)
        throw InputError(fmt::format("bad frame list '{}': the step must be 1 or more", text));
    }
    int last = parse_int(trim(rest), text);
    if (last < first)
      throw InputError(fmt::format("bad frame range '{}': it ends before it starts (write {}-{})",
                                   part, last, first));
    if ((static_cast<long>(last) - first) / step + frames.size() > kMaxFramesInList)
      throw InputError(
          fmt::format("bad frame list '{}': more than {} frames", text, kMaxFramesInList));
    for (long f = first; f <= last; f += step) frames.push_back(static_cast<int>(f));
  }
  // First occurrence kept, in order; a set, not a scan per frame (a million frames is O(n log n)).
  std::vector<int> unique;
  std::set<int> seen;
  for (int f : frames)
    if (seen.insert(f).second) unique.push_back(f);
  return unique;
}

bool has_frame_token(const std::string& pattern) {
  return pattern.find('#') != std::string::npos || pattern.find("$F") != std::string::npos;
}

std::string expand_frame_pattern(const std::string& pattern, int frame) {
  auto padded = [&](size_t width) {
    if (width > kMaxPadding)
      throw InputError(
          fmt::format("'{}': a frame number padded to more than {} digits "
                      "(a typo?)",
                      pattern, kMaxPadding));
    std::string digits = fmt::format("{}", std::abs(static_cast<long>(frame)));
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return (frame < 0 ? "-" : "") + digits;
  };
  std::string out;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] == '#') {
      size_t j = i;
      while (j < pattern.size() && pattern[j] == '#') ++j;
      out += padded(j - i);
      i = j;
    } else if (pattern.compare(i, 2, "$F") == 0) {
      size_t j = i + 2, width = 0;
      // Held just past the limit: "$F2000000000" must not overflow on the way.
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
        width = std::min(width * 10 + size_t(pattern[j++] - '0'), kMaxPadding + 1);
      out += padded(width);
      i = j;
    } else {
      out += pattern[i++];
    }
  }
  return out;
}

}  // namespace tsun
