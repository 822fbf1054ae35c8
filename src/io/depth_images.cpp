// PNG (libpng) and TIFF (libtiff) images. Library errors are turned into a reason string: libpng's
// through its error callback and longjmp, libtiff's through a per-handle error handler. Sizes are
// bounded before any allocation so that fuzzed headers cannot exhaust memory.
#include "floor_features/io/frame_files.h"

#include <png.h>
#include <tiffio.h>

#include <csetjmp>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <memory>

namespace floor_features
{
namespace
{
constexpr std::uint32_t kMaxImageSide = 16384;                  // [px]
constexpr std::uint64_t kMaxImagePixels = 64ull * 1024 * 1024;  // [px]

void setError(std::string* error, const std::string& what)
{
  if (error)
    *error = what;
}

struct FileCloser
{
  void operator()(std::FILE* f) const
  {
    if (f)
      std::fclose(f);
  }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// ------------------------------------------------------------------------------------------------
// PNG

struct PngErrorContext
{
  char message[256] = { 0 };
};

void pngError(png_structp png, png_const_charp message)
{
  auto* context = static_cast<PngErrorContext*>(png_get_error_ptr(png));
  if (context)
    std::snprintf(context->message, sizeof(context->message), "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp)
{
  // Warnings (e.g. a bad ancillary chunk) do not make the pixels wrong.
}

/// What a PNG read produces. Lives outside the setjmp frame so that nothing with a destructor is skipped.
struct PngPixels
{
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int channels = 0;
  int bit_depth = 0;  ///< 8 or 16 after the transforms
  std::vector<std::uint8_t> bytes;
  std::vector<png_bytep> rows;
};

enum class PngWant
{
  kGray16,
  kGrayOrRgb8
};

// Only plain C objects are created after setjmp here; `out` and `context` belong to the caller.
bool readPngPixels(std::FILE* file, PngWant want, PngPixels& out, PngErrorContext& context, std::string& why)
{
  png_byte signature[8];
  if (std::fread(signature, 1, 8, file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
  {
    why = "not a PNG file";
    return false;
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &context, pngError, pngWarning);
  if (!png)
  {
    why = "libpng: out of memory";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info)
  {
    png_destroy_read_struct(&png, nullptr, nullptr);
    why = "libpng: out of memory";
    return false;
  }
  if (setjmp(png_jmpbuf(png)))
  {
    png_destroy_read_struct(&png, &info, nullptr);
    why = std::string("bad PNG: ") + context.message;
    return false;
  }
  png_set_user_limits(png, kMaxImageSide, kMaxImageSide);
  png_set_chunk_malloc_max(png, 64u * 1024u * 1024u);
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);

  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  const int colour = png_get_color_type(png, info);
  if (static_cast<std::uint64_t>(width) * height > kMaxImagePixels)
  {
    png_destroy_read_struct(&png, &info, nullptr);
    why = "PNG too large";
    return false;
  }
  if (want == PngWant::kGray16)
  {
    if (colour != PNG_COLOR_TYPE_GRAY || bit_depth != 16)
    {
      png_destroy_read_struct(&png, &info, nullptr);
      why = "depth PNG must be 16-bit single-channel grey (colour type " + std::to_string(colour) + ", " +
            std::to_string(bit_depth) + " bit)";
      return false;
    }
    // PNG stores 16-bit samples big-endian.
    const std::uint16_t probe = 1;
    if (*reinterpret_cast<const std::uint8_t*>(&probe) == 1)
      png_set_swap(png);
    out.channels = 1;
    out.bit_depth = 16;
  }
  else
  {
    if (colour == PNG_COLOR_TYPE_PALETTE)
      png_set_palette_to_rgb(png);
    if (colour == PNG_COLOR_TYPE_GRAY && bit_depth < 8)
      png_set_expand_gray_1_2_4_to_8(png);
    if (bit_depth == 16)
      png_set_strip_16(png);
    if (colour & PNG_COLOR_MASK_ALPHA)
      png_set_strip_alpha(png);
    const bool grey = colour == PNG_COLOR_TYPE_GRAY || colour == PNG_COLOR_TYPE_GRAY_ALPHA;
    out.channels = grey ? 1 : 3;
    out.bit_depth = 8;
  }
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  const std::size_t expected = static_cast<std::size_t>(width) * out.channels * (out.bit_depth / 8);
  if (row_bytes != expected)
  {
    png_destroy_read_struct(&png, &info, nullptr);
    why = "unexpected PNG row size " + std::to_string(row_bytes) + " B";
    return false;
  }
  out.width = width;
  out.height = height;
  out.bytes.resize(row_bytes * height);
  out.rows.resize(height);
  for (png_uint_32 r = 0; r < height; ++r)
    out.rows[r] = out.bytes.data() + r * row_bytes;
  png_read_image(png, out.rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool writePng(const std::string& path, int width, int height, int colour_type, int bit_depth, const std::uint8_t* data,
              std::size_t row_bytes, bool swap16, std::string* error)
{
  if (width <= 0 || height <= 0 || data == nullptr)
  {
    setError(error, "cannot write an empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
    return false;
  }
  FilePtr file(std::fopen(path.c_str(), "wb"));
  if (!file)
  {
    setError(error, "cannot open '" + path + "' for writing");
    return false;
  }
  PngErrorContext context;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, pngError, pngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info)
  {
    png_destroy_write_struct(&png, &info);
    setError(error, "libpng: out of memory");
    return false;
  }
  // Row pointers are computed on the fly: nothing owning is created after setjmp.
  if (setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, &info);
    setError(error, "cannot write '" + path + "': " + context.message);
    return false;
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (swap16)
    png_set_swap(png);
  for (int r = 0; r < height; ++r)
    png_write_row(png, const_cast<png_bytep>(data + static_cast<std::size_t>(r) * row_bytes));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0)
  {
    setError(error, "cannot write '" + path + "'");
    return false;
  }
  if (error)
    error->clear();
  return true;
}

// ------------------------------------------------------------------------------------------------
// TIFF

int tiffError(TIFF*, void* user_data, const char* module, const char* fmt, va_list ap)
{
  auto* message = static_cast<std::string*>(user_data);
  if (message && message->empty())
  {
    char text[256];
    std::vsnprintf(text, sizeof(text), fmt, ap);
    *message = std::string(module ? module : "libtiff") + ": " + text;
  }
  return 1;  // handled: nothing on stderr
}

int tiffWarning(TIFF*, void*, const char*, const char*, va_list)
{
  return 1;  // e.g. unknown private tags: harmless
}

struct TiffCloser
{
  void operator()(TIFF* t) const
  {
    if (t)
      TIFFClose(t);
  }
};

bool readTiff16(const std::string& path, DepthImage16& depth, std::string& why)
{
  std::string library_message;
  TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
  if (!options)
  {
    why = "libtiff: out of memory";
    return false;
  }
  TIFFOpenOptionsSetErrorHandlerExtR(options, tiffError, &library_message);
  TIFFOpenOptionsSetWarningHandlerExtR(options, tiffWarning, nullptr);
  TIFFOpenOptionsSetMaxSingleMemAlloc(options, 256 * 1024 * 1024);
  std::unique_ptr<TIFF, TiffCloser> tiff(TIFFOpenExt(path.c_str(), "r", options));
  TIFFOpenOptionsFree(options);
  auto fail = [&](const std::string& what)
  {
    why = library_message.empty() ? what : what + " (" + library_message + ")";
    return false;
  };
  if (!tiff)
    return fail("not a readable TIFF file");

  std::uint32_t width = 0, height = 0;
  std::uint16_t bits = 0, samples = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
  if (!TIFFGetField(tiff.get(), TIFFTAG_IMAGEWIDTH, &width) || !TIFFGetField(tiff.get(), TIFFTAG_IMAGELENGTH, &height))
    return fail("TIFF without image size");
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tiff.get(), TIFFTAG_PLANARCONFIG, &planar);
  if (width == 0 || height == 0 || width > kMaxImageSide || height > kMaxImageSide ||
      static_cast<std::uint64_t>(width) * height > kMaxImagePixels)
    return fail("implausible TIFF size " + std::to_string(width) + "x" + std::to_string(height));
  if (bits != 16 || samples != 1 || (format != SAMPLEFORMAT_UINT && format != SAMPLEFORMAT_INT))
    return fail("depth TIFF must be 16-bit unsigned single-channel (" + std::to_string(bits) + " bit, " +
                std::to_string(samples) + " samples, format " + std::to_string(format) + ")");

  depth.width = static_cast<int>(width);
  depth.height = static_cast<int>(height);
  depth.data.assign(static_cast<std::size_t>(width) * height, 0);
  if (TIFFIsTiled(tiff.get()))
  {
    std::uint32_t tile_w = 0, tile_h = 0;
    if (!TIFFGetField(tiff.get(), TIFFTAG_TILEWIDTH, &tile_w) ||
        !TIFFGetField(tiff.get(), TIFFTAG_TILELENGTH, &tile_h) || tile_w == 0 || tile_h == 0 ||
        tile_w > kMaxImageSide || tile_h > kMaxImageSide)
      return fail("TIFF with bad tiles");
    const tmsize_t tile_bytes = TIFFTileSize(tiff.get());
    if (tile_bytes < static_cast<tmsize_t>(tile_w) * tile_h * 2)
      return fail("TIFF tile size inconsistent");
    std::vector<std::uint16_t> tile(static_cast<std::size_t>(tile_bytes) / 2 + 1);
    for (std::uint32_t ty = 0; ty < height; ty += tile_h)
      for (std::uint32_t tx = 0; tx < width; tx += tile_w)
      {
        if (TIFFReadTile(tiff.get(), tile.data(), tx, ty, 0, 0) < 0)
          return fail("truncated or corrupt TIFF tile");
        for (std::uint32_t r = 0; r < tile_h && ty + r < height; ++r)
          for (std::uint32_t c = 0; c < tile_w && tx + c < width; ++c)
            depth.data[static_cast<std::size_t>(ty + r) * width + tx + c] =
                tile[static_cast<std::size_t>(r) * tile_w + c];
      }
  }
  else
  {
    if (TIFFScanlineSize(tiff.get()) != static_cast<tmsize_t>(width) * 2)
      return fail("TIFF scanline size inconsistent");
    for (std::uint32_t r = 0; r < height; ++r)
      if (TIFFReadScanline(tiff.get(), depth.data.data() + static_cast<std::size_t>(r) * width, r, 0) < 0)
        return fail("truncated or corrupt TIFF at row " + std::to_string(r));
  }
  if (!library_message.empty())
    return fail("corrupt TIFF");
  return true;
}

}  // namespace

bool readDepthImage(const std::string& path, DepthImage16& depth, std::string* error)
{
  // Chosen by content, not by name: a mislabelled file still gets the right reader or a clear refusal.
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file)
  {
    setError(error, "cannot open '" + path + "'");
    return false;
  }
  unsigned char magic[4] = { 0, 0, 0, 0 };
  const std::size_t got = std::fread(magic, 1, 4, file.get());
  std::rewind(file.get());
  std::string why;
  bool ok = false;
  if (got == 4 && magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G')
  {
    PngPixels pixels;
    PngErrorContext context;
    ok = readPngPixels(file.get(), PngWant::kGray16, pixels, context, why);
    if (ok)
    {
      depth.width = static_cast<int>(pixels.width);
      depth.height = static_cast<int>(pixels.height);
      depth.data.resize(static_cast<std::size_t>(pixels.width) * pixels.height);
      std::memcpy(depth.data.data(), pixels.bytes.data(), depth.data.size() * 2u);
    }
  }
  else if (got == 4 && ((magic[0] == 'I' && magic[1] == 'I') || (magic[0] == 'M' && magic[1] == 'M')))
  {
    file.reset();
    DepthImage16 read;
    read.depth_scale_m = depth.depth_scale_m;
    ok = readTiff16(path, read, why);
    if (ok)
      depth = std::move(read);
  }
  else
  {
    why = "neither a PNG nor a TIFF file";
  }
  if (!ok)
  {
    setError(error, "'" + path + "': " + why);
    return false;
  }
  if (error)
    error->clear();
  return true;
}

bool writeDepthPng16(const std::string& path, const DepthImage16& depth, std::string* error)
{
  if (depth.data.size() !=
      static_cast<std::size_t>(std::max(depth.width, 0)) * static_cast<std::size_t>(std::max(depth.height, 0)))
  {
    setError(error, "depth image size does not match its data");
    return false;
  }
  const std::uint16_t probe = 1;
  const bool little_endian = *reinterpret_cast<const std::uint8_t*>(&probe) == 1;
  return writePng(path, depth.width, depth.height, PNG_COLOR_TYPE_GRAY, 16,
                  reinterpret_cast<const std::uint8_t*>(depth.data.data()), static_cast<std::size_t>(depth.width) * 2u,
                  little_endian, error);
}

bool writePngGray8(const std::string& path, int width, int height, const std::uint8_t* data, std::string* error)
{
  return writePng(path, width, height, PNG_COLOR_TYPE_GRAY, 8, data, static_cast<std::size_t>(std::max(width, 0)),
                  false, error);
}

bool writePngRgb8(const std::string& path, int width, int height, const std::uint8_t* rgb, std::string* error)
{
  return writePng(path, width, height, PNG_COLOR_TYPE_RGB, 8, rgb, static_cast<std::size_t>(std::max(width, 0)) * 3u,
                  false, error);
}

bool readPng8(const std::string& path, int& width, int& height, int& channels, std::vector<std::uint8_t>& data,
              std::string* error)
{
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file)
  {
    setError(error, "cannot open '" + path + "'");
    return false;
  }
  PngPixels pixels;
  PngErrorContext context;
  std::string why;
  if (!readPngPixels(file.get(), PngWant::kGrayOrRgb8, pixels, context, why))
  {
    setError(error, "'" + path + "': " + why);
    return false;
  }
  width = static_cast<int>(pixels.width);
  height = static_cast<int>(pixels.height);
  channels = pixels.channels;
  data = std::move(pixels.bytes);
  if (error)
    error->clear();
  return true;
}

}  // namespace floor_features
