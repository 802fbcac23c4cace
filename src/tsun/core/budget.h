// Limits on the memory and work tsun predicts before it starts, for what has no scene key of
// its own (strokes files, painting files). Read from the environment each time they are asked
// (no global state): TSUN_MAX_MEMORY_MB (default 8192) and TSUN_MAX_WORK (default 1e9 steps:
// bristle steps of the brush, cells visited placing paint2d's knots; about 20 s of brush).
#pragma once
#include <string>

namespace tsun {

double max_memory_mb();
double max_work();

// "... more than the limit of N (TSUN_MAX_...); raise it with TSUN_...=M": the end of a refusal.
std::string memory_limit_text(double needed_mb);
std::string work_limit_text(double needed);

}  // namespace tsun
