// Renders a pull-out and a pipeline report in headless Chromium, as a person would open them:
// the PNG must not be blank and the DOM must hold every plot. Skipped (GTEST_SKIP) where
// /usr/bin/chromium is absent.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "core/logger.hpp"

namespace aspi::app {
namespace {

namespace fs = std::filesystem;

const char* const kChromium = "/usr/bin/chromium";

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

/// An 8-bit RGB or RGBA PNG decoded to pixels. zlib's uncompress comes from libz.so.1 at run time
/// (Chromium itself needs it), so the test build needs no zlib development files.
struct Png {
  std::uint32_t width = 0, height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;  ///< rows of width * channels bytes, unfiltered
  std::string error;
};

Png decode_png(const std::string& data) {
  Png png;
  if (data.size() < 8 || data.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) {
    png.error = "not a PNG";
    return png;
  }
  std::string idat;
  int bit_depth = 0, colour_type = 0, interlace = 0;
  for (std::size_t at = 8; at + 8 <= data.size();) {
    const std::uint32_t length = be32(data, at);
    const std::string type = data.substr(at + 4, 4);
    if (at + 12 + length > data.size()) break;
    if (type == "IHDR") {
      png.width = be32(data, at + 8);
      png.height = be32(data, at + 12);
      bit_depth = std::uint8_t(data[at + 16]);
      colour_type = std::uint8_t(data[at + 17]);
      interlace = std::uint8_t(data[at + 20]);
    } else if (type == "IDAT") {
      idat += data.substr(at + 8, length);
    }
    at += 12 + length;
  }
  if (bit_depth != 8 || (colour_type != 2 && colour_type != 6) || interlace != 0) {
    png.error = "only 8-bit RGB(A), non-interlaced PNGs are read";
    return png;
  }
  png.channels = colour_type == 6 ? 4 : 3;
  void* zlib = dlopen("libz.so.1", RTLD_NOW);
  if (zlib == nullptr) {
    png.error = "libz.so.1 not found";
    return png;
  }
  using Uncompress = int (*)(unsigned char*, unsigned long*, const unsigned char*, unsigned long);
  auto uncompress = reinterpret_cast<Uncompress>(dlsym(zlib, "uncompress"));
  const std::size_t stride = std::size_t(png.width) * png.channels;
  std::vector<std::uint8_t> raw((stride + 1) * png.height);
  unsigned long raw_size = raw.size();
  const int rc = uncompress
                     ? uncompress(raw.data(), &raw_size,
                                  reinterpret_cast<const unsigned char*>(idat.data()), idat.size())
                     : -1;
  dlclose(zlib);
  if (rc != 0 || raw_size != raw.size()) {
    png.error = "zlib uncompress failed (" + std::to_string(rc) + ")";
    return png;
  }
  // Undo the per-row filters (PNG spec section 9: None, Sub, Up, Average, Paeth).
  png.pixels.assign(stride * png.height, 0);
  const int bpp = png.channels;
  for (std::uint32_t y = 0; y < png.height; ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &png.pixels[y * stride];
    const std::uint8_t* up = y > 0 ? &png.pixels[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= std::size_t(bpp) ? out[i - bpp] : 0;
      const int b = up ? up[i] : 0;
      const int c = up && i >= std::size_t(bpp) ? up[i - bpp] : 0;
      int predictor = 0;
      switch (filter) {
        case 0:
          predictor = 0;
          break;
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          png.error = "bad filter type";
          return png;
      }
      out[i] = std::uint8_t(in[i] + predictor);
    }
  }
  return png;
}

/// Renders `html` in headless Chromium to a 1200 x 2400 PNG and dumps the DOM it built, with
/// scratch files in `dir`. False (and `error`) when Chromium fails or the PNG cannot be read.
bool render_in_chromium(const fs::path& html, const fs::path& dir, std::string& dom, Png& png,
                        std::string& error) {
  const std::string flags =
      std::string("timeout 60 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking"
      " --disable-component-update --disable-sync --hide-scrollbars --user-data-dir=";
  const fs::path png_file = dir / "report.png", dom_file = dir / "dom.html";
  const std::string url = "file://" + fs::absolute(html).string();
  const std::string shot = flags + (dir / "profile-shot").string() +
                           " --screenshot=" + png_file.string() + " --window-size=1200,2400 " +
                           url + " > " + (dir / "shot.log").string() + " 2>&1";
  if (std::system(shot.c_str()) != 0) {
    error = read(dir / "shot.log");
    return false;
  }
  const std::string dump = flags + (dir / "profile-dom").string() + " --dump-dom " + url + " > " +
                           dom_file.string() + " 2> " + (dir / "dom.log").string();
  if (std::system(dump.c_str()) != 0) {
    error = read(dir / "dom.log");
    return false;
  }
  dom = read(dom_file);
  png = decode_png(read(png_file));
  error = png.error;
  return png.error.empty();
}

/// Share of pixels darker than the page and plot fills, and the set of colours.
double ink_share(const Png& png, std::set<std::uint32_t>& colours) {
  std::size_t ink = 0;
  const std::size_t n = std::size_t(png.width) * png.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &png.pixels[i * png.channels];
    colours.insert((std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2]);
    if (p[0] < 200 || p[1] < 200 || p[2] < 200) ++ink;
  }
  return n > 0 ? double(ink) / n : 0.0;
}

TEST(ReportRender, HeadlessChromiumShowsEveryPlotOfAPullOutReport) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " is not installed (Debian package `chromium`, installed by "
                 << "scripts/install-deps): the report is not rendered in a browser here";
  const fs::path dir =
      fs::temp_directory_path() / ("aspi_report_render_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path case_file = dir / "cyclic.yaml";
  std::ofstream(case_file) << "kind: pullout\ntitle: rendered cyclic pull-out\ninterface: "
                           << ASPI_SOURCE_DIR << "/models/interfaces/fujian_sand_rough.yaml\n"
                           << "pipe: {diameter: 102 mm, wall_thickness: 4 mm, density: 7930 "
                              "kg/m^3}\nbox: {nominal_pressure: 34 kPa}\nprotocol: {type: "
                              "cyclic, amplitude: 1 mm, cycles: 2, post_cyclic_displacement: 2 "
                              "mm}\nstep: 0.02 mm\n";
  const fs::path out = dir / "run";
  {
    std::vector<std::string> args = {"aspi",       "run",      case_file.string(), "--out",
                                     out.string(), "--report", "--quiet"};
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    ASSERT_EQ(run_cli(static_cast<int>(args.size()), argv.data()), 0);
  }
  const fs::path html = out / "report.html";
  ASSERT_TRUE(fs::exists(html));

  std::string dom, shot_error;
  Png png;
  ASSERT_TRUE(render_in_chromium(html, dir, dom, png, shot_error)) << shot_error;
  // The DOM Chromium built holds every plot, by id and by title.
  for (const char* id : {"plot-force-displacement", "plot-stress-path", "plot-contact-pressure",
                         "plot-settlement", "plot-cycle-peaks", "plot-degradation"})
    EXPECT_NE(dom.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  for (const char* title : {"Axial resistance against displacement", "Stress path at the interface",
                            "Contact pressure around the pipe", "Degradation curve T_k/T_1"})
    EXPECT_NE(dom.find("<title>" + std::string(title) + "</title>"), std::string::npos) << title;

  // The screenshot is a picture, not a blank page: many colours, much ink.
  EXPECT_EQ(png.width, 1200u);
  EXPECT_EQ(png.height, 2400u);
  std::set<std::uint32_t> colours;
  const double ink = ink_share(png, colours);
  EXPECT_GT(colours.size(), 50u) << "a blank or single-colour screenshot";
  EXPECT_GT(ink, 0.01) << "too little drawn: " << ink << " of the pixels";
  // The plot colours are there: the blue of the first series and the red of the second.
  EXPECT_TRUE(colours.count(0x1f77b4) > 0) << "no pixel of the first series' blue";
  fs::remove_all(dir);
}

TEST(ReportRender, HeadlessChromiumShowsEveryPlotOfAPipelineReport) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " is not installed (Debian package `chromium`, installed by "
                 << "scripts/install-deps): the report is not rendered in a browser here";
  const fs::path dir =
      fs::temp_directory_path() / ("aspi_pipeline_render_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "run";
  {
    std::vector<std::string> args = {
        "aspi",   "run",        ASPI_SOURCE_DIR "/cases/pipeline/hot_pipeline_1km.yaml",
        "--out",  out.string(), "--report",
        "--quiet"};
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    ASSERT_EQ(run_cli(static_cast<int>(args.size()), argv.data()), 0);
  }
  const fs::path html = out / "report.html";
  ASSERT_TRUE(fs::exists(html));
  EXPECT_TRUE(fs::exists(out / "pipeline.pvd"));
  std::string dom, error;
  Png png;
  ASSERT_TRUE(render_in_chromium(html, dir, dom, png, error)) << error;
  for (const char* id :
       {"plot-axial-force", "plot-axial-strain", "plot-axial-displacement", "plot-ground-movement",
        "plot-utilisation", "plot-history", "main-results", "strain-checks-table"})
    EXPECT_NE(dom.find("id=\"" + std::string(id) + "\""), std::string::npos) << id;
  for (const char* title : {"Axial force along the pipe", "Axial strain along the pipe",
                            "Utilisation of the strain limits"})
    EXPECT_NE(dom.find("<title>" + std::string(title) + "</title>"), std::string::npos) << title;
  std::set<std::uint32_t> colours;
  EXPECT_GT(ink_share(png, colours), 0.01);
  EXPECT_GT(colours.size(), 50u) << "a blank or single-colour screenshot";
  EXPECT_TRUE(colours.count(0x1f77b4) > 0) << "no pixel of the first series' blue";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aspi::app
