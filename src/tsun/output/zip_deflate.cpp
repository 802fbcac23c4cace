#include "tsun/output/zip_deflate.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <isa-l.h>
#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <climits>
#include <memory>

namespace tsun {
namespace {

// zlib's own compress2(), through its stream interface (which this file does not replace).
int zlib_stream(uint8_t* dest, unsigned long* dest_size, const uint8_t* source,
                unsigned long source_size, int level) {
  z_stream s{};
  int err = deflateInit(&s, level);
  if (err != Z_OK) return err;
  s.next_in = const_cast<Bytef*>(source);
  s.next_out = dest;
  unsigned long left_in = source_size, left_out = *dest_size;
  do {  // avail_in and avail_out are 32 bits: fed in pieces, as zlib's compress2 does
    if (s.avail_out == 0) {
      s.avail_out = uInt(std::min<unsigned long>(left_out, UINT_MAX));
      left_out -= s.avail_out;
    }
    if (s.avail_in == 0) {
      s.avail_in = uInt(std::min<unsigned long>(left_in, UINT_MAX));
      left_in -= s.avail_in;
    }
    err = deflate(&s, left_in ? Z_NO_FLUSH : Z_FINISH);
  } while (err == Z_OK);
  *dest_size = s.total_out;
  deflateEnd(&s);
  return err == Z_STREAM_END ? Z_OK : err;
}

}  // namespace

int deflate_zlib_stream(uint8_t* dest, unsigned long* dest_size, const uint8_t* source,
                        unsigned long source_size, int level) {
  if (level == Z_DEFAULT_COMPRESSION) level = 6;
  if (level < 0 || level > 9) return Z_STREAM_ERROR;
  if (level == 0) return zlib_stream(dest, dest_size, source, source_size, level);
  if (level <= 3 && source_size <= UINT32_MAX) {
    // ISA-L's level 2, for zlib's quick levels: no larger than zlib's level 1 within 1% on
    // tsun's frames, and a fifth of libdeflate's time.
    isal_zstream s;
    isal_deflate_stateless_init(&s);
    const std::unique_ptr<uint8_t[]> level_buffer(new uint8_t[ISAL_DEF_LVL2_DEFAULT]);
    s.level = 2, s.level_buf = level_buffer.get(), s.level_buf_size = ISAL_DEF_LVL2_DEFAULT;
    s.gzip_flag = IGZIP_ZLIB;
    s.next_in = const_cast<uint8_t*>(source), s.avail_in = uint32_t(source_size);
    s.next_out = dest, s.avail_out = uint32_t(std::min<unsigned long>(*dest_size, UINT32_MAX));
    s.end_of_stream = 1, s.flush = NO_FLUSH;
    if (isal_deflate_stateless(&s) == COMP_OK) {
      *dest_size = s.total_out;
      return Z_OK;
    }
    // No room for ISA-L's stream: zlib's may still fit (compress2's contract is zlib's).
    return zlib_stream(dest, dest_size, source, source_size, level);
  }
  libdeflate_compressor* compressor = libdeflate_alloc_compressor(level);
  if (!compressor) return Z_MEM_ERROR;
  const size_t written =
      libdeflate_zlib_compress(compressor, source, source_size, dest, *dest_size);
  libdeflate_free_compressor(compressor);
  if (written == 0) return zlib_stream(dest, dest_size, source, source_size, level);
  *dest_size = written;
  return Z_OK;
}

std::string exr_zip_deflater() {
  if (dlsym(RTLD_DEFAULT, "compress2") == reinterpret_cast<void*>(&compress2))
    return fmt::format("ISA-L {}.{} (levels 1-3), libdeflate {} (4-9)", ISAL_MAJOR_VERSION,
                       ISAL_MINOR_VERSION, LIBDEFLATE_VERSION_STRING);
  return std::string("zlib ") + zlibVersion();
}

}  // namespace tsun

// The definition OpenEXR's zip compressor binds to in the tsun executable (zip_deflate.h).
extern "C" int compress2(Bytef* dest, uLongf* dest_len, const Bytef* source, uLong source_len,
                         int level) {
  return tsun::deflate_zlib_stream(dest, dest_len, source, source_len, level);
}
