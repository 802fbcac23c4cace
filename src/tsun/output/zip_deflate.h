// The EXR's zip blocks deflated by libdeflate rather than zlib. OpenEXR 3.1 (Debian 12)
// compresses each zip block with zlib's compress2(); tsun's executable defines compress2
// itself (zip_deflate.cpp), and the dynamic linker binds OpenEXR's call to the executable's
// definition before libz's. The stream is standard zlib format, so every EXR reader inflates
// it as before, to the same pixels; libdeflate makes it about twice as fast as zlib at the
// same level, and no larger (the four-style 1080p frame's 13 channels: 0.57 s of one core
// against 1.18 s at level 1).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace tsun {

// zlib's compress2() contract, by libdeflate: `source` into the zlib stream at `dest`, whose
// capacity *dest_size gives and which is set to the stream's length. Returns zlib's Z_OK,
// Z_BUF_ERROR (no room) or Z_STREAM_ERROR (a level outside -1..9). Level -1 is zlib's default
// (6), and 0 (stored, no compression) is zlib's own.
int deflate_zlib_stream(uint8_t* dest, unsigned long* dest_size, const uint8_t* source,
                        unsigned long source_size, int level);

// What deflates OpenEXR's zip blocks in this process, with its version, for the render's
// stats: "libdeflate 1.14" where the program's compress2() is this file's (the linker exports
// it from any program that links it with OpenEXR, which calls compress2), else "zlib 1.2.13".
std::string exr_zip_deflater();

}  // namespace tsun
