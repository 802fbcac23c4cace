// The EXR's zip blocks deflated by ISA-L and libdeflate rather than zlib. OpenEXR 3.1 (Debian
// 12) compresses each zip block with zlib's compress2(); tsun defines compress2 itself
// (zip_deflate.cpp), the linker exports it from the executable (OpenEXR, which it links, calls
// one), and the dynamic linker binds OpenEXR's calls to it before libz's. The stream is
// standard zlib format, so every EXR reader inflates it as before, to the same pixels. zlib's
// quick levels (1-3, tsun's default zip:1) go to ISA-L's igzip at its level 2: on the
// four-style 1080p frame's 13 channels 0.14 s of one core against zlib's 1.46 s and
// libdeflate's 0.59 s, files within 1% of zlib's level 1 (0.7% larger there, 0.6% smaller for
// the outline and the Cryptomatte frames). Levels 4-9 go to libdeflate at the same level,
// which is quicker than zlib and no larger.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace tsun {

// zlib's compress2() contract, by ISA-L or libdeflate: `source` into the zlib stream at `dest`,
// whose capacity *dest_size gives and which is set to the stream's length. Returns zlib's Z_OK,
// Z_BUF_ERROR (no room) or Z_STREAM_ERROR (a level outside -1..9). Level -1 is zlib's default
// (6), and 0 (stored, no compression) is zlib's own.
int deflate_zlib_stream(uint8_t* dest, unsigned long* dest_size, const uint8_t* source,
                        unsigned long source_size, int level);

// What deflates OpenEXR's zip blocks in this process, with its version, for the render's
// stats: "ISA-L 2.30 (levels 1-3), libdeflate 1.14 (4-9)" where the program's compress2() is this
// file's (the linker exports it from any program that links it with OpenEXR, which calls
// compress2), else "zlib 1.2.13".
std::string exr_zip_deflater();

}  // namespace tsun
